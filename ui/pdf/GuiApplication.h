#pragma once

namespace tmsarch {

// Makes sure a QGuiApplication exists (fonts and SVG rendering need one),
// creating one on the offscreen platform when there is no display. Call from
// the main thread; a no-op inside the GUI.
void ensureGuiApplication();

}  // namespace tmsarch
