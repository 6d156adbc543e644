// glance/gl.h moved to glance/gl/gl.h in glance 0.3 (the headers by module); this
// forwarding header is kept for one release and goes in 0.4.
#pragma once

#include "glance/gl/gl.h"
