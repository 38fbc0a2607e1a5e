#pragma once

namespace rgbd::ui {

// Registers the resources compiled into the ui library (icons); call once
// after the QApplication exists. Needed because the library is static.
void InitResources();

}  // namespace rgbd::ui
