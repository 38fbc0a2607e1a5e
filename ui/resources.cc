#include "ui/resources.h"

#include <QtGlobal>

// Q_INIT_RESOURCE must be used outside any namespace.
static void InitRgbdResources() { Q_INIT_RESOURCE(rgbdtrack); }

namespace rgbd::ui {

void InitResources() { InitRgbdResources(); }

}  // namespace rgbd::ui
