// glance/core/version.h at run time: glance's version, and Embree's, oneTBB's and OpenEXR's as each
// library reports it (not the headers glance was built with).
#include "glance/core/version.h"

#include <embree3/rtcore.h>
#include <openexr.h>
#include <oneapi/tbb/version.h>

#include <string>

namespace glance {

std::string_view version() { return GLANCE_VERSION_STRING; }

LibraryVersions library_versions() {
    LibraryVersions v;
    // Embree reports MAJOR * 10000 + MINOR * 100 + PATCH from a device.
    if (RTCDevice device = rtcNewDevice("threads=1")) {
        const long n = long(rtcGetDeviceProperty(device, RTC_DEVICE_PROPERTY_VERSION));
        rtcReleaseDevice(device);
        v.embree = std::to_string(n / 10000) + "." + std::to_string(n / 100 % 100) + "." + std::to_string(n % 100);
    }
    v.tbb = TBB_runtime_version();
    int major = 0, minor = 0, patch = 0;
    const char* extra = nullptr;
    exr_get_library_version(&major, &minor, &patch, &extra);
    v.openexr = std::to_string(major) + "." + std::to_string(minor) + "." + std::to_string(patch) + (extra ? extra : "");
    return v;
}

} // namespace glance
