#include "tools/compose.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <algorithm>

namespace illum {

namespace {

// Debian's fonts-dejavu-core (installed by scripts/setup.sh); OIIO finds it by name
// under /usr/share/fonts.
constexpr const char* kFont = "DejaVuSans";

}  // namespace

Image composePanels(const std::vector<LabelledPanel>& panels, int gap, bool* labelsDrawn,
                    int fontSize) {
    int width = 0, height = 0, lines = 1;
    for (const LabelledPanel& panel : panels) {
        width += panel.image.width() + (width > 0 ? gap : 0);
        height = std::max(height, panel.image.height());
        lines = std::max(
            lines, 1 + int(std::count(panel.label.begin(), panel.label.end(), '\n')));
    }
    const int kLabelHeight = lines * (fontSize + 4) + 6;
    Image sheet(std::max(width, 1), height + kLabelHeight, Color(0.02f));
    OIIO::ImageBuf strip(
        OIIO::ImageSpec(std::max(width, 1), kLabelHeight, 3, OIIO::TypeDesc::FLOAT));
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
        drawn = OIIO::ImageBufAlgo::render_text(strip, left + 6, fontSize + 2,
                                                panel.label, fontSize, kFont, white) &&
                drawn;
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

Image composeGrid(const std::vector<LabelledPanel>& panels, int columns, int gap,
                  bool* labelsDrawn, int fontSize) {
    std::vector<Image> rows;
    bool drawn = true;
    for (size_t first = 0; first < panels.size(); first += size_t(columns)) {
        std::vector<LabelledPanel> row(
            panels.begin() + first,
            panels.begin() + std::min(panels.size(), first + columns));
        bool rowDrawn = true;
        rows.push_back(composePanels(row, gap, &rowDrawn, fontSize));
        drawn = drawn && rowDrawn;
    }
    int width = 1, height = 0;
    for (const Image& row : rows) {
        width = std::max(width, row.width());
        height += row.height() + (height > 0 ? gap : 0);
    }
    Image sheet(width, std::max(height, 1), Color(0.02f));
    int top = 0;
    for (const Image& row : rows) {
        for (int y = 0; y < row.height(); ++y)
            for (int x = 0; x < row.width(); ++x) sheet.at(x, top + y) = row.at(x, y);
        top += row.height() + gap;
    }
    if (labelsDrawn) *labelsDrawn = drawn;
    return sheet;
}

Image thumbnail(const Image& image, int width) {
    width = std::clamp(width, 1, std::max(image.width(), 1));
    int height = std::max(1, image.height() * width / std::max(image.width(), 1));
    Image small(width, height);
    for (int y = 0; y < height; ++y) {
        int y0 = y * image.height() / height,
            y1 = std::max(y0 + 1, (y + 1) * image.height() / height);
        for (int x = 0; x < width; ++x) {
            int x0 = x * image.width() / width,
                x1 = std::max(x0 + 1, (x + 1) * image.width() / width);
            Color sum(0.0f);
            for (int v = y0; v < y1; ++v)
                for (int u = x0; u < x1; ++u) sum += image.at(u, v);
            small.at(x, y) = sum / float((x1 - x0) * (y1 - y0));
        }
    }
    return small;
}

}  // namespace illum
