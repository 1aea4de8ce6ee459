// SHA-256 (FIPS 180-4, section 6.2) of a byte string, as 64 lowercase hex digits: the digest that
// the provenance of every output records for each input file, over the exact bytes read.
#pragma once

#include <string>
#include <string_view>

namespace hexapod::io {

std::string sha256_hex(std::string_view bytes);

}  // namespace hexapod::io
