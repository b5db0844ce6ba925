#pragma once
// The k smallest of the values offered one by one, kept in a max-heap (the
// largest of them on top): one pass and k slots instead of a copy of all the
// values for partial_sort or nth_element, which give the same values.
#include <algorithm>
#include <cstddef>
#include <vector>

namespace sf {

template <class T>
class LowestValues {
public:
  explicit LowestValues(size_t k) : k_(k) { heap_.reserve(k); }
  void offer(T v) {
    if (heap_.size() < k_) {
      heap_.push_back(v);
      std::push_heap(heap_.begin(), heap_.end());
    } else if (k_ > 0 && v < heap_.front()) {
      std::pop_heap(heap_.begin(), heap_.end());
      heap_.back() = v;
      std::push_heap(heap_.begin(), heap_.end());
    }
  }
  // The largest kept: the k-th smallest offered once k were.
  T largest() const { return heap_.front(); }
  // The kept values, ascending.
  std::vector<T> ascending() const {
    std::vector<T> out = heap_;
    std::sort_heap(out.begin(), out.end());
    return out;
  }

private:
  size_t k_;
  std::vector<T> heap_;
};

}  // namespace sf
