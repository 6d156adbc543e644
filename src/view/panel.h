// Internal to the view module: the Dear ImGui panel of `glance view`, every look parameter's
// widget in one place (panel.cpp), editing a ViewState.
#pragma once

#include "view/state.h"

#include <string>

namespace glance::view {

/// What the panel shows beside the state: the frame time and the renderer's sum and name.
struct PanelStatus {
    double frame_ms = 0.0; ///< smoothed
    int passes = 0;
    std::string renderer;
};

/// Draws the panel (within an ImGui frame; nothing if the state hides it) and commits its edits
/// to state. Returns true if its screenshot button was pressed.
bool draw_panel(ViewState& state, const PanelStatus& status);

} // namespace glance::view
