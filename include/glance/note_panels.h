// glance/note_panels.h moved to glance/render/note_panels.h in glance 0.3 (the headers by module); this
// forwarding header is kept for one release and goes in 0.4.
#pragma once

#include "glance/render/note_panels.h"
