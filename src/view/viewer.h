// Internal to the view module, its entry for the cli module: `glance view`'s window (GLFW 3.3, OpenGL 3.3 core), drawn by GlRenderer
// (glance/gl/gl.h) with a Dear ImGui panel of every look parameter. Below the CLI, which parses the
// options and loads the files; docs/VIEWER.md has the keys and the design.
#pragma once

#include "glance/env/env.h"
#include "glance/io/file_access.h"
#include "glance/image/image.h"
#include "glance/render/render.h"
#include "glance/scene/scene.h"

#include <optional>
#include <string>
#include <vector>

namespace glance::view {

struct ViewJob {
    Scene scene;
    std::string model_name; ///< as given, for the title and messages
    Environment env;        ///< as loaded: full range, turned by env_rotate (the viewer takes it over)
    std::string env_name;
    EnvRange range = EnvRange::Hdr;
    float env_rotate = 0.0f;    ///< degrees, what env is turned by
    RenderSettings settings;    ///< the look and film of `render`; film size = the framebuffer's
    WriteOptions output;        ///< exposure and tone map of the display, and of screenshots
    ReadLimits read;            ///< for files dropped on the window
    int frames = 0;             ///< > 0: render this many frames, write the screenshot, exit
    std::string screenshot;     ///< the file --frames writes, and the screenshot key's (empty: glance-view-N.png)
    float spin = 0.0f;          ///< degrees the camera turns about the target each frame
    std::vector<std::string> drops; ///< files handled as if dropped on the window after the first frame
    std::string keys;           ///< keys pressed after the first frame (and the drops): 1-4 f r s h
    /// A left-button drag in window coordinates: pressed at (x0, y0), moved to (x1, y1) and
    /// released, all within one frame, through the handlers the window's events reach.
    struct Drag {
        double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    };
    std::vector<Drag> drags;    ///< after the keys, in the same frame (--drag; programs and tests)
    bool timings = false;       ///< with frames: a JSON line of frame times on stderr
    bool quiet = false;
};

/// Opens the window and runs until it is closed (or, with frames, until they are done). Returns
/// 1 if a step of the script (drops, keys, drags, the frames' screenshot) failed, or, with
/// frames, if anything reported an error; 0 otherwise. Throws glance::Error with one line where
/// no window or OpenGL 3.3 core context can be made.
int run(ViewJob job);

} // namespace glance::view
