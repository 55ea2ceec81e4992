#include "tools/compose.h"

#include <fontconfig/fontconfig.h>
#include <ft2build.h>
#include FT_FREETYPE_H

#include <algorithm>
#include <memory>
#include <mutex>

namespace illum {

namespace {

// Debian's fonts-dejavu-core (installed by scripts/setup.sh), found through fontconfig.
constexpr const char* kFont = "DejaVu Sans";

// The font file fontconfig matches for kFont, if it is DejaVu Sans itself (a fallback
// to another family would change the sheets from machine to machine); empty if absent.
std::string fontFile() {
    static std::once_flag once;
    static std::string found;
    std::call_once(once, [] {
        FcConfig* config = FcInitLoadConfigAndFonts();
        if (!config) return;
        FcPattern* pattern = FcNameParse(reinterpret_cast<const FcChar8*>(kFont));
        FcConfigSubstitute(config, pattern, FcMatchPattern);
        FcDefaultSubstitute(pattern);
        FcResult result;
        FcPattern* match = FcFontMatch(config, pattern, &result);
        FcChar8* file = nullptr;
        FcChar8* family = nullptr;
        if (match && FcPatternGetString(match, FC_FILE, 0, &file) == FcResultMatch &&
            FcPatternGetString(match, FC_FAMILY, 0, &family) == FcResultMatch &&
            std::string(reinterpret_cast<const char*>(family)) == kFont) {
            found = reinterpret_cast<const char*>(file);
        }
        if (match) FcPatternDestroy(match);
        FcPatternDestroy(pattern);
        FcConfigDestroy(config);
    });
    return found;
}

// White text drawn over `strip`'s pixels (x, y) of `width` columns: line k's baseline
// at top + fontSize + 2 + k (fontSize + 4), each glyph's coverage as its opacity.
// Returns false, drawing nothing, when the font cannot be loaded.
bool drawText(Image& strip, int left, const std::string& text, int fontSize) {
    std::string file = fontFile();
    if (file.empty()) return false;
    FT_Library library;
    if (FT_Init_FreeType(&library) != 0) return false;
    std::unique_ptr<FT_LibraryRec_, FT_Error (*)(FT_Library)> libraryOwner(
        library, FT_Done_FreeType);
    FT_Face face;
    if (FT_New_Face(library, file.c_str(), 0, &face) != 0) return false;
    std::unique_ptr<FT_FaceRec_, FT_Error (*)(FT_Face)> faceOwner(face, FT_Done_Face);
    if (FT_Set_Pixel_Sizes(face, 0, FT_UInt(fontSize)) != 0) return false;
    int penX = left, baseline = fontSize + 2;
    for (unsigned char character : text) {
        if (character == '\n') {
            penX = left;
            baseline += fontSize + 4;
            continue;
        }
        if (FT_Load_Char(face, character, FT_LOAD_RENDER) != 0) continue;
        const FT_GlyphSlot glyph = face->glyph;
        const FT_Bitmap& bitmap = glyph->bitmap;
        for (int row = 0; row < int(bitmap.rows); ++row) {
            int y = baseline - glyph->bitmap_top + row;
            if (y < 0 || y >= strip.height()) continue;
            for (int column = 0; column < int(bitmap.width); ++column) {
                int x = penX + glyph->bitmap_left + column;
                if (x < 0 || x >= strip.width()) continue;
                float coverage = bitmap.buffer[row * bitmap.pitch + column] / 255.0f;
                Color& pixel = strip.at(x, y);
                pixel = pixel * (1.0f - coverage) + Color(coverage);
            }
        }
        penX += int(glyph->advance.x >> 6);
    }
    return true;
}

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
    Image strip(std::max(width, 1), kLabelHeight, Color(0.02f));
    bool drawn = true;
    int left = 0;
    for (const LabelledPanel& panel : panels) {
        for (int y = 0; y < panel.image.height(); ++y) {
            for (int x = 0; x < panel.image.width(); ++x) {
                sheet.at(left + x, kLabelHeight + y) = panel.image.at(x, y);
            }
        }
        drawn = drawText(strip, left + 6, panel.label, fontSize) && drawn;
        left += panel.image.width() + gap;
    }
    for (int y = 0; y < kLabelHeight; ++y) {
        for (int x = 0; x < sheet.width(); ++x) sheet.at(x, y) = strip.at(x, y);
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
