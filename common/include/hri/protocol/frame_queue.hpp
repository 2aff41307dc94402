#pragma once
// Fixed-capacity FIFO of frames: what the portable core fills and the port drains. No heap.
#include <cstddef>

#include <hri/protocol/can_frame.hpp>

namespace hri::protocol {

template <std::size_t Capacity>
class FrameQueue {
 public:
  bool push(const CanFrame& f) {
    if (size_ == Capacity) {
      ++overflows_;
      return false;
    }
    frames_[(head_ + size_) % Capacity] = f;
    ++size_;
    return true;
  }
  bool pop(CanFrame& out) {
    if (size_ == 0) return false;
    out = frames_[head_];
    head_ = (head_ + 1) % Capacity;
    --size_;
    return true;
  }
  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  void clear() { head_ = size_ = 0; }
  std::size_t overflows() const { return overflows_; }
  const CanFrame& operator[](std::size_t i) const { return frames_[(head_ + i) % Capacity]; }

 private:
  std::array<CanFrame, Capacity> frames_{};
  std::size_t head_ = 0;
  std::size_t size_ = 0;
  std::size_t overflows_ = 0;
};

}  // namespace hri::protocol
