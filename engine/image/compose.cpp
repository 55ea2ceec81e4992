#include "engine/image/compose.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <algorithm>

namespace illum {

namespace {

constexpr int kLabelHeight = 28;
constexpr int kFontSize = 18;
// Debian's fonts-dejavu-core (installed by scripts/setup.sh); OIIO finds it by name
// under /usr/share/fonts.
constexpr const char* kFont = "DejaVuSans";

}  // namespace

Image composePanels(const std::vector<LabelledPanel>& panels, int gap, bool* labelsDrawn) {
    int width = 0, height = 0;
    for (const LabelledPanel& panel : panels) {
        width += panel.image.width() + (width > 0 ? gap : 0);
        height = std::max(height, panel.image.height());
    }
    Image sheet(std::max(width, 1), height + kLabelHeight, Color(0.02f));
    OIIO::ImageBuf strip(OIIO::ImageSpec(std::max(width, 1), kLabelHeight, 3, OIIO::TypeDesc::FLOAT));
    OIIO::ImageBufAlgo::fill(strip, {0.02f, 0.02f, 0.02f});
    bool drawn = true;
    int left = 0;
    for (const LabelledPanel& panel : panels) {
        for (int y = 0; y < panel.image.height(); ++y) {
            for (int x = 0; x < panel.image.width(); ++x) {
                sheet.at(left + x, kLabelHeight + y) = panel.image.at(x, y);
            }
        }
        float white[3] = {1.0f, 1.0f, 1.0f};
        drawn = OIIO::ImageBufAlgo::render_text(strip, left + 6, kLabelHeight - 8, panel.label,
                                                kFontSize, kFont, white) && drawn;
        left += panel.image.width() + gap;
    }
    for (int y = 0; y < kLabelHeight; ++y) {
        for (int x = 0; x < sheet.width(); ++x) {
            float rgb[3];
            strip.getpixel(x, y, rgb, 3);
            sheet.at(x, y) = Color(rgb[0], rgb[1], rgb[2]);
        }
    }
    if (labelsDrawn) *labelsDrawn = drawn;
    return sheet;
}

}  // namespace illum
