#include "delimited/delimited.hpp"

#include <cstdint>

#include <google/protobuf/io/coded_stream.h>

namespace percept::delimited {

using google::protobuf::io::CodedOutputStream;

void append(const google::protobuf::MessageLite& message, std::string& out) {
  const std::size_t size = message.ByteSizeLong();
  const auto size32 = static_cast<std::uint32_t>(size);
  const std::size_t prefix = CodedOutputStream::VarintSize32(size32);
  const std::size_t start = out.size();
  out.resize(start + prefix + size);
  auto* p = reinterpret_cast<std::uint8_t*>(out.data() + start);
  CodedOutputStream::WriteVarint32ToArray(size32, p);
  message.SerializeWithCachedSizesToArray(p + prefix);
}

std::string encode(const google::protobuf::MessageLite& message) {
  std::string out;
  append(message, out);
  return out;
}

void Decoder::feed(std::string_view bytes) {
  if (failed_) return;
  if (pos_ > 0 && pos_ * 2 >= buf_.size()) {  // compact: keep the buffer bounded
    buf_.erase(0, pos_);
    pos_ = 0;
  }
  buf_.append(bytes);
}

Decoder::Status Decoder::fail(std::string_view code, std::string message) {
  failed_ = true;
  error_ = ParseError{std::string(code), std::move(message), consumed_};
  return Status::kFailed;
}

Decoder::Status Decoder::next(std::string_view& payload) {
  if (failed_) return Status::kFailed;
  std::uint64_t size = 0;
  std::size_t i = pos_;
  for (int shift = 0;; shift += 7) {
    if (i >= buf_.size()) return Status::kNeedMore;
    if (shift > 28) {
      return fail(kErrBadVarint, "length prefix longer than 5 bytes at stream offset " +
                                     std::to_string(consumed_));
    }
    const auto byte = static_cast<std::uint8_t>(buf_[i++]);
    size |= static_cast<std::uint64_t>(byte & 0x7f) << shift;
    if ((byte & 0x80) == 0) break;
  }
  if (size > max_bytes_) {
    return fail(kErrTooLarge, "message of " + std::to_string(size) + " bytes exceeds the limit of " +
                                  std::to_string(max_bytes_));
  }
  if (buf_.size() - i < size) return Status::kNeedMore;
  payload = std::string_view(buf_).substr(i, static_cast<std::size_t>(size));
  consumed_ += (i - pos_) + static_cast<std::size_t>(size);
  pos_ = i + static_cast<std::size_t>(size);
  return Status::kMessage;
}

Decoder::Status Decoder::next(google::protobuf::MessageLite& message) {
  std::string_view payload;
  const Status s = next(payload);
  if (s != Status::kMessage) return s;
  if (!message.ParseFromArray(payload.data(), static_cast<int>(payload.size()))) {
    error_ = ParseError{std::string(kErrBadMessage),
                        "a " + message.GetTypeName() + " of " + std::to_string(payload.size()) +
                            " bytes did not parse",
                        consumed_ - payload.size()};
    return Status::kFailed;
  }
  return Status::kMessage;
}

}  // namespace percept::delimited
