#pragma once
// One line of perceptd's text port as a ServerMessage: (frame ...) lines
// through frame_text::read, and the replies (hello ...), (ok ...),
// (pong ...), (error ...) as Hello, Ack, Pong and Error (docs/network.md).

#include <string_view>

#include "error/result.hpp"
#include "percept.pb.h"

namespace percept::client {

// Error code of a line that is well-formed but no reply we know.
inline constexpr std::string_view kErrBadReply = "bad_reply";

Result<v1::ServerMessage> read_text_message(std::string_view line);

}  // namespace percept::client
