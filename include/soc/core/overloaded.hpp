#pragma once
// An overload set of lambdas for std::visit: every alternative needs a case, so a variant that
// gains an alternative does not compile until each visit handles it.
//
//   std::visit(soc::Overloaded{[](const A& a) { ... }, [](const B& b) { ... }}, v);

namespace soc {

template <class... F>
struct Overloaded : F... {
  using F::operator()...;
};
template <class... F>
Overloaded(F...) -> Overloaded<F...>;

}  // namespace soc
