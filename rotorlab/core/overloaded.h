#pragma once
// The std::visit helper: Overloaded{[](const A&) {...}, [](const B&) {...}} is one callable with an
// overload per alternative, so a params variant gains a case by adding a lambda.

namespace rotorlab {

template <class... Fs>
struct Overloaded : Fs... {
  using Fs::operator()...;
};
template <class... Fs>
Overloaded(Fs...) -> Overloaded<Fs...>;

}  // namespace rotorlab
