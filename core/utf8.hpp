// UTF-8 validity (RFC 3629: no overlong forms, no surrogates, nothing past U+10FFFF). Result files
// are JSON and CSV read by tools that expect UTF-8, and YAML 1.2 text is Unicode: input text and
// the paths the program records are checked with this before anything is written.
#pragma once

#include <cstddef>
#include <string_view>

namespace hb {

// The byte offset of the first byte that does not begin a valid UTF-8 sequence, or npos.
std::size_t firstInvalidUtf8(std::string_view s);

}  // namespace hb
