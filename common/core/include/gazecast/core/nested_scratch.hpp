// Storage of the calling thread for a function that a callback it calls may enter again on the same thread.
#pragma once

#include <cstddef>
#include <memory>
#include <vector>

namespace gazecast {

// The calling thread's T for a function that a callback it calls may enter again on the same thread (a
// result sink forecasting another device): each depth of entry has its own T, kept with its storage for the
// thread's next call at that depth, with what that call left in it. Hold one for the whole call; give each
// function its own T, so that no other function's call finds its contents.
template <class T>
class NestedScratch {
 public:
  NestedScratch() {
    std::vector<std::unique_ptr<T>>& kept = Kept();
    if (kept.size() <= Depth()) kept.push_back(std::make_unique<T>());
    mine_ = kept[Depth()++].get();
  }
  ~NestedScratch() { --Depth(); }
  NestedScratch(const NestedScratch&) = delete;
  NestedScratch& operator=(const NestedScratch&) = delete;

  T& operator*() const { return *mine_; }
  T* operator->() const { return mine_; }

 private:
  static std::vector<std::unique_ptr<T>>& Kept() {
    thread_local std::vector<std::unique_ptr<T>> kept;
    return kept;
  }
  static size_t& Depth() {
    thread_local size_t depth = 0;
    return depth;
  }
  T* mine_;
};

}  // namespace gazecast
