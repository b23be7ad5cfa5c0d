// A queue of at most `capacity` elements (oldest first) whose slots are reused: pushing
// returns the slot of an element popped earlier, with its contents as they were, so that the
// vectors inside it keep their capacity. The per-frame containers of the Localizer (the
// window's frames, the detection history, the Ψ window) use it: once every slot has been
// used, pushing and popping allocate nothing (a std::deque allocates and frees a chunk
// every few elements).
#pragma once

#include <cstddef>
#include <vector>

namespace lanegeo::core {

template <class T>
class SlotRing {
 public:
  explicit SlotRing(std::size_t capacity = 1) { reserve(capacity); }

  /// Grows the capacity to at least `capacity` (never shrinks); keeps the elements.
  void reserve(std::size_t capacity) {
    if (capacity <= slots_.size()) return;
    std::vector<T> grown(capacity);
    for (std::size_t k = 0; k < size_; ++k) grown[k] = std::move((*this)[k]);
    slots_ = std::move(grown);
    head_ = 0;
  }

  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  std::size_t capacity() const { return slots_.size(); }

  T& operator[](std::size_t k) { return slots_[(head_ + k) % slots_.size()]; }
  const T& operator[](std::size_t k) const { return slots_[(head_ + k) % slots_.size()]; }
  T& front() { return (*this)[0]; }
  const T& front() const { return (*this)[0]; }
  T& back() { return (*this)[size_ - 1]; }
  const T& back() const { return (*this)[size_ - 1]; }

  /// Appends a slot and returns it, holding whatever it held before: the caller sets every
  /// field. Full: the capacity doubles (an allocation; size the ring for the steady state).
  T& pushSlot() {
    if (size_ == slots_.size()) reserve(2 * slots_.size() + 1);
    ++size_;
    return back();
  }
  void popFront() {
    if (size_ == 0) return;
    head_ = (head_ + 1) % slots_.size();
    --size_;
  }
  /// Empties the ring; the slots keep their contents for reuse.
  void clear() {
    size_ = 0;
    head_ = 0;
  }

  template <class Ring, class Ref>
  class Iter {
   public:
    Iter(Ring* ring, std::size_t k) : ring_(ring), k_(k) {}
    Ref operator*() const { return (*ring_)[k_]; }
    Iter& operator++() {
      ++k_;
      return *this;
    }
    bool operator!=(const Iter& o) const { return k_ != o.k_; }

   private:
    Ring* ring_;
    std::size_t k_;
  };
  Iter<SlotRing, T&> begin() { return {this, 0}; }
  Iter<SlotRing, T&> end() { return {this, size_}; }
  Iter<const SlotRing, const T&> begin() const { return {this, 0}; }
  Iter<const SlotRing, const T&> end() const { return {this, size_}; }

 private:
  std::vector<T> slots_;
  std::size_t head_ = 0;
  std::size_t size_ = 0;
};

}  // namespace lanegeo::core
