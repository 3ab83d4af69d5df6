// SPDX-License-Identifier: MIT
#pragma once

#include <string>
#include <string_view>

namespace deroa::geometry {

/// `bytes` in base64 (RFC 4648, with padding, no line breaks), e.g. for a `data:` URI.
/// @throws deroa::Error for more than 2³¹ − 1 bytes (GDAL's CPLBase64Encode takes an int).
std::string base64Encode(std::string_view bytes);

}  // namespace deroa::geometry
