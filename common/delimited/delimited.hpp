#pragma once
// Length-delimited protobuf framing for streams (TCP): each message is
// preceded by its size as a base-128 varint, exactly as protobuf's
// SerializeDelimitedToOstream writes it.

#include <cstddef>
#include <string>
#include <string_view>

#include <google/protobuf/message_lite.h>

#include "error/parse_error.hpp"

namespace percept::delimited {

inline constexpr std::string_view kErrBadVarint = "bad_length_prefix";
inline constexpr std::string_view kErrTooLarge = "message_too_large";
inline constexpr std::string_view kErrBadMessage = "bad_message";

// Appends the size prefix and the serialized message to `out`.
void append(const google::protobuf::MessageLite& message, std::string& out);
std::string encode(const google::protobuf::MessageLite& message);

// Incremental decoder: feed it bytes as they arrive, take whole messages out.
// A corrupt length prefix or an oversized message leaves the stream unusable
// (a length-delimited stream cannot resynchronise): the decoder then stays
// failed and the connection should be closed. A payload that does not parse
// as the expected message is reported but the stream goes on.
class Decoder {
 public:
  enum class Status { kMessage, kNeedMore, kFailed };

  explicit Decoder(std::size_t max_message_bytes = 1u << 20) : max_bytes_(max_message_bytes) {}

  void feed(std::string_view bytes);
  // kMessage: `payload` is the next message's bytes, valid until the next
  // call to feed() or next(). kFailed: error() says why.
  Status next(std::string_view& payload);
  // Like next(), parsing the payload into `message`. A payload that does not
  // parse gives kFailed for this message only, with error() set; the
  // following call goes on with the next message.
  Status next(google::protobuf::MessageLite& message);

  bool failed() const { return failed_; }
  const ParseError& error() const { return error_; }
  std::size_t buffered_bytes() const { return buf_.size() - pos_; }
  std::size_t consumed_bytes() const { return consumed_; }

 private:
  Status fail(std::string_view code, std::string message);

  std::size_t max_bytes_;
  std::string buf_;
  std::size_t pos_ = 0;
  std::size_t consumed_ = 0;  // bytes of whole messages taken out so far
  bool failed_ = false;
  ParseError error_;
};

}  // namespace percept::delimited
