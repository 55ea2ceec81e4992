#pragma once
// std::visit over a closed set with one lambda per case: Overloaded{[](const A&) {...},
// [](const B&) {...}}. With no generic case, a type added to the variant and not handled
// is a compile error at every such visit.

namespace illum {

template <typename... Cases>
struct Overloaded : Cases... {
    using Cases::operator()...;
};
template <typename... Cases>
Overloaded(Cases...) -> Overloaded<Cases...>;

}  // namespace illum
