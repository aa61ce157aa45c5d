// Text from the network, made safe for a log line: bounded, and with control and non-ASCII bytes escaped.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace gazecast {

// The longest device id, frame id or object label the service accepts, in bytes.
constexpr std::size_t kMaxIdBytes = 64;

// `text` with every byte outside printable ASCII (and the backslash) written as \xNN, cut after `max_bytes`
// input bytes with the total length noted: "glasses-01", "ab\x0acd", "aaaa...(100000 bytes)".
std::string Printable(std::string_view text, std::size_t max_bytes = kMaxIdBytes);

}  // namespace gazecast
