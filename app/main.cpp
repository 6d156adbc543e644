// The glance program: all of it lives in the library (glance/cli.h).
#include "glance/cli.h"

int main(int argc, char** argv) { return glance::cli::run(argc, argv); }
