// libFuzzer target: bytes as an image file for illum::readImage and readImageMetadata,
// the readers `illum check` and `illum compare` use (PNG, OpenEXR, TIFF, JPEG).
//
// The format is the file's own: its magic bytes pick the extension it is written under
// (<tmp>/fuzz.png, .exr, .tif or .jpg), so that every seed and its mutations reach their
// format's reader; bytes with no known magic go to the reader their first byte picks.
//
// Expected: an image, or an illum::Error naming the file. Anything else (another
// exception, a crash, UB, a leak, a hang, an allocation past -rss_limit_mb) is a finding.

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "engine/core/error.h"
#include "engine/image/image_io.h"
#include "fuzz_support.h"

namespace {

const char* extensionOf(std::string_view bytes) {
    if (bytes.starts_with("\x89PNG")) return ".png";
    if (bytes.starts_with("\x76\x2f\x31\x01")) return ".exr";
    if (bytes.starts_with("II*") || bytes.starts_with("MM\0*")) return ".tif";
    if (bytes.starts_with("\xff\xd8")) return ".jpg";
    static const char* const kAny[] = {".png", ".exr", ".tif", ".jpg"};
    return kAny[bytes.empty() ? 0 : uint8_t(bytes[0]) % 4];
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    std::string_view bytes(reinterpret_cast<const char*>(data), size);
    const std::string path =
        (illum::fuzz::tempDir() / (std::string("fuzz") + extensionOf(bytes))).string();
    illum::fuzz::writeFile(path, bytes);
    try {
        illum::Image image = illum::readImage(path);
        (void)image;
    } catch (const illum::Error&) {
        // the documented outcome for a file that is not a readable image
    }
    try {
        illum::readImageMetadata(path);
    } catch (const illum::Error&) {
    }
    return 0;
}
