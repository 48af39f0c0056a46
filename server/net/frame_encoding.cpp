#include "net/frame_encoding.hpp"

#include "delimited/delimited.hpp"
#include "frame_text/frame_text.hpp"

namespace percept::net {

v1::Frame apply_view(const v1::Frame& frame, const View& view) {
  v1::Frame out = frame;
  if (!view.free_space) out.clear_free_space();
  if (view.kinds_mask != 0) {
    auto* objects = out.mutable_objects();
    int kept = 0;
    for (int i = 0; i < objects->size(); ++i) {
      if (view.kinds_mask & (1u << static_cast<unsigned>(objects->Get(i).kind()))) {
        if (kept != i) objects->SwapElements(kept, i);
        ++kept;
      }
    }
    objects->DeleteSubrange(kept, objects->size() - kept);
  }
  return out;
}

namespace {

std::string encode_viewed(const v1::Frame& viewed, const View& view, Wire wire) {
  if (view.format == v1::PROTOBUF) {
    v1::ServerMessage m;
    *m.mutable_frame() = viewed;
    return wire == Wire::kProtoStream ? delimited::encode(m) : m.SerializeAsString();
  }
  frame_text::WriteOptions o;
  o.dialect = view.format == v1::SEXP_LITERAL ? frame_text::Dialect::kLiteral : frame_text::Dialect::kGrouped;
  o.extended = !view.paper_keys_only;
  std::string out = frame_text::write(viewed, o);
  out += '\n';
  return out;
}

void drop_detail(v1::Frame& f) {
  for (auto& o : *f.mutable_objects()) {
    o.clear_box();
    o.clear_centroid();
  }
  f.clear_timings();
  f.clear_ir();
}

}  // namespace

std::string encode_frame(const v1::Frame& frame, const View& view, Wire wire) {
  return encode_viewed(apply_view(frame, view), view, wire);
}

Buffer FrameEncodings::get(const View& view, Wire wire) {
  auto& slot = cache_[{view, wire}];
  if (!slot) slot = std::make_shared<const std::string>(encode_frame(*frame_, view, wire));
  return slot;
}

Buffer FrameEncodings::made(const View& view, Wire wire) const {
  const auto it = cache_.find({view, wire});
  return it == cache_.end() ? Buffer{} : it->second;
}

Buffer FrameEncodings::datagram(const View& view, std::size_t max_bytes, Trim& trim) {
  auto& slot = datagrams_[{view, max_bytes}];
  if (!slot.first && slot.second != Trim::kTooLarge) {
    Buffer whole = get(view, Wire::kProtoDatagram);
    if (whole->size() <= max_bytes) {
      slot = {whole, Trim::kWhole};
    } else {
      v1::Frame f = apply_view(*frame_, view);
      f.clear_free_space();
      std::string s = encode_viewed(f, view, Wire::kProtoDatagram);
      Trim t = Trim::kNoFreeSpace;
      if (s.size() > max_bytes) {
        drop_detail(f);
        s = encode_viewed(f, view, Wire::kProtoDatagram);
        t = Trim::kNoDetail;
      }
      slot = s.size() <= max_bytes ? std::pair{std::make_shared<const std::string>(std::move(s)), t}
                                   : std::pair{Buffer{}, Trim::kTooLarge};
    }
  }
  trim = slot.second;
  return slot.first;
}

}  // namespace percept::net
