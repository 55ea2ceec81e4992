#pragma once
// Contact sheets for comparisons: panels side by side under text labels.

#include <string>
#include <vector>

#include "engine/image/image.h"

namespace illum {

struct LabelledPanel {
    Image image;  // linear intensities, like a render
    std::string label;
};

// The panels left to right, `gap` pixels apart, under a strip holding each label. The
// labels are drawn in DejaVu Sans when it is installed; without a font the
// strip stays empty (and `labelsDrawn` says so).
// Labels may hold several lines ('\n'); `fontSize` is in pixels.
Image composePanels(const std::vector<LabelledPanel>& panels, int gap = 8,
                    bool* labelsDrawn = nullptr, int fontSize = 18);

// Rows of at most `columns` labelled panels, stacked top to bottom.
Image composeGrid(const std::vector<LabelledPanel>& panels, int columns, int gap = 8,
                  bool* labelsDrawn = nullptr, int fontSize = 18);

// `image` shrunk to `width` pixels across (aspect kept) by averaging boxes of pixels.
Image thumbnail(const Image& image, int width);

}  // namespace illum
