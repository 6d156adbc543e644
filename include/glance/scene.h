// glance/scene.h moved to glance/scene/scene.h in glance 0.3 (the headers by module); this
// forwarding header is kept for one release and goes in 0.4.
#pragma once

#include "glance/scene/scene.h"
