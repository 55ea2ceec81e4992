#pragma once
// The one way illum writes an output file (images, reports, glTF exports): whole or not
// at all. The file is written into a temporary beside it and renamed onto it, so that
// the path holds the old file or the whole new one, never a part, and a failed write
// leaves nothing behind.

#include <functional>
#include <string>
#include <string_view>

namespace illum {

// `write(temporary)` fills the temporary, which is then renamed onto `path`. The
// temporary is temporaryFor(path): in `path`'s folder, with its extension (for writers
// that choose the format by it). If `write` throws or the rename fails, the temporary is
// removed and Error is thrown: "writing PATH failed: REASON", any mention of the
// temporary in REASON shown as `path`.
void writeFileAtomically(const std::string& path,
                         const std::function<void(const std::string& temporary)>& write);

// `bytes` as the file `path`, the same way.
void writeFileAtomically(const std::string& path, std::string_view bytes);

// The temporary for `path`: ".STEM.partial-PID.EXT" in the same folder.
std::string temporaryFor(const std::string& path);

}  // namespace illum
