#include "client/message_decoder.hpp"

#include "client/text_replies.hpp"
#include "sexp/reader.hpp"

namespace percept::client {

MessageDecoder::MessageDecoder(Wire wire, std::size_t max_message_bytes)
    : wire_(wire), max_bytes_(max_message_bytes), proto_(max_message_bytes) {}

void MessageDecoder::feed(std::string_view bytes) {
  if (wire_ == Wire::kProto) {
    proto_.feed(bytes);
  } else {
    text_.append(bytes);
  }
}

bool MessageDecoder::failed() const { return wire_ == Wire::kProto && proto_.failed(); }

std::optional<Result<v1::ServerMessage>> MessageDecoder::next() {
  if (wire_ == Wire::kText) return next_line();
  v1::ServerMessage message;
  switch (proto_.next(message)) {
    case delimited::Decoder::Status::kMessage:
      return Result<v1::ServerMessage>(std::move(message));
    case delimited::Decoder::Status::kNeedMore:
      return std::nullopt;
    case delimited::Decoder::Status::kFailed:
      break;
  }
  return Result<v1::ServerMessage>(proto_.error());
}

std::optional<Result<v1::ServerMessage>> MessageDecoder::next_line() {
  while (true) {
    const auto newline = text_.find('\n');
    if (newline == std::string::npos) {
      if (text_.size() <= max_bytes_) return std::nullopt;
      text_.clear();  // drop what we have of the long line, and the rest up to its end
      if (skipping_) return std::nullopt;
      skipping_ = true;
      return Result<v1::ServerMessage>(ParseError{std::string(sexp::kErrTooLong),
                                                  "a line longer than " + std::to_string(max_bytes_) + " bytes",
                                                  0});
    }
    std::string line = text_.substr(0, newline);
    text_.erase(0, newline + 1);
    if (skipping_) {  // the end of a line already reported
      skipping_ = false;
      continue;
    }
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    return read_text_message(line);
  }
}

Result<v1::ServerMessage> decode_datagram(std::string_view datagram) {
  if (!datagram.empty() && datagram.front() == '(') {
    while (!datagram.empty() && (datagram.back() == '\n' || datagram.back() == '\r')) datagram.remove_suffix(1);
    return read_text_message(datagram);
  }
  v1::ServerMessage message;
  if (!message.ParseFromArray(datagram.data(), static_cast<int>(datagram.size()))) {
    return ParseError{std::string(delimited::kErrBadMessage), "a datagram that is not a ServerMessage", 0};
  }
  return message;
}

}  // namespace percept::client
