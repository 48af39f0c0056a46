#pragma once
// A published frame in every form its subscribers asked for, each encoded
// once into a shared, immutable buffer (one per distinct view and wire), so
// a thousand clients of the same view cost one encoding.

#include <cstddef>
#include <map>
#include <memory>
#include <string>
#include <utility>

#include "net/commands.hpp"
#include "net/replies.hpp"
#include "percept.pb.h"

namespace percept::net {

using Buffer = std::shared_ptr<const std::string>;

// The frame as a view sees it: only the kinds asked for, the free-space grid
// only when asked for.
v1::Frame apply_view(const v1::Frame& frame, const View& view);
// One frame for one wire: a text line with its newline (either text format),
// or a ServerMessage, length-prefixed for a stream or bare for a datagram.
std::string encode_frame(const v1::Frame& frame, const View& view, Wire wire);

// How far a frame had to be cut to fit a datagram (docs/network.md).
enum class Trim { kWhole, kNoFreeSpace, kNoDetail, kTooLarge };

class FrameEncodings {
 public:
  explicit FrameEncodings(std::shared_ptr<const v1::Frame> frame) : frame_(std::move(frame)) {}

  const v1::Frame& frame() const { return *frame_; }
  Buffer get(const View& view, Wire wire);
  // A view and wire get() made before; null otherwise. Safe from several
  // threads at once while nothing calls get() or datagram().
  Buffer made(const View& view, Wire wire) const;
  // For a datagram of at most `max_bytes`: the whole frame when it fits,
  // else without free space, else without boxes, centroids, timings and IR;
  // null when even that is too large. `trim` says which.
  Buffer datagram(const View& view, std::size_t max_bytes, Trim& trim);
  std::size_t encodings() const { return cache_.size() + datagrams_.size(); }

 private:
  std::shared_ptr<const v1::Frame> frame_;
  std::map<std::pair<View, Wire>, Buffer> cache_;
  std::map<std::pair<View, std::size_t>, std::pair<Buffer, Trim>> datagrams_;
};

}  // namespace percept::net
