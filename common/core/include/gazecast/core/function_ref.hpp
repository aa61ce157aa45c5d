// A callable passed to a function that calls it only during that call (a result sink, a callback). Unlike
// std::function it refers to the caller's callable instead of copying it, so passing a lambda never
// allocates; the callable must outlive the call, as an argument does. Only for parameters: a FunctionRef
// variable made from a lambda expression refers to a temporary gone at the end of its line.
#pragma once

#include <functional>
#include <memory>
#include <type_traits>
#include <utility>

namespace gazecast {

template <class Signature>
class FunctionRef;

template <class R, class... Args>
class FunctionRef<R(Args...)> {
 public:
  template <class F, class = std::enable_if_t<!std::is_same_v<std::decay_t<F>, FunctionRef> &&
                                              std::is_invocable_r_v<R, F&, Args...>>>
  FunctionRef(F&& callable) noexcept  // implicit: a lambda is passed where a FunctionRef is asked for
      : callable_(const_cast<void*>(static_cast<const void*>(std::addressof(callable)))),
        call_([](void* c, Args... args) -> R {
          auto& f = *static_cast<std::remove_reference_t<F>*>(c);
          if constexpr (std::is_void_v<R>)
            std::invoke(f, std::forward<Args>(args)...);  // what it returns is dropped, as std::function does
          else
            return std::invoke(f, std::forward<Args>(args)...);
        }) {}

  R operator()(Args... args) const { return call_(callable_, std::forward<Args>(args)...); }

 private:
  void* callable_;
  R (*call_)(void*, Args...);
};

}  // namespace gazecast
