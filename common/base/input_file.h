// Reading a whole input file into memory, bounded: a folder, a missing file, a file
// larger than the input limit (common/base/resource_limits.h; /dev/zero included) or, for
// text formats, binary data are refused in one line naming the file, before the memory
// is spent. A FIFO is read until its writer closes it, as `cat` does.
#pragma once
#include <string>

namespace ocular {

// TextOrGzip: text unless the file starts with the gzip magic (then the caller inflates
// it and checks the result).
enum class InputKind { Text, TextOrGzip, Binary };

// `what` names the kind of file in messages ("scene file", "radius table").
std::string read_input_file(const std::string& path, const std::string& what, InputKind kind);

// InputError "<name>: binary data (a NUL byte at offset N), not a <what>" if
// data[0, size) holds a NUL byte (no text format Ocular reads has one); `offset` is where
// `data` starts in the file.
void check_text(const char* data, size_t size, const std::string& name, const std::string& what, size_t offset = 0);

}  // namespace ocular
