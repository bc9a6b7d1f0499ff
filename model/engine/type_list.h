// type_list.h — a list of types and the two things done with it: visit each in
// order, and call the one at a run-time index.
//
//   for_each_type<List>(fn)       fn.template operator()<T>(k) for the k-th type T, in order
//   with_type<List>(k, fn)        fn.template operator()<T>() for the k-th type; false if k is out of range
#pragma once

#include <cstddef>
#include <utility>

namespace demv {

template <class... T>
struct TypeList {
  static constexpr std::size_t size = sizeof...(T);
};

namespace type_list_detail {
template <class... T, class Fn, std::size_t... K>
constexpr void for_each(TypeList<T...>, Fn& fn, std::index_sequence<K...>) {
  (fn.template operator()<T>(K), ...);
}
template <class... T, class Fn, std::size_t... K>
constexpr bool with(TypeList<T...>, std::size_t k, Fn& fn, std::index_sequence<K...>) {
  return ((K == k ? (fn.template operator()<T>(), true) : false) || ...);
}
}  // namespace type_list_detail

template <class List, class Fn>
constexpr void for_each_type(Fn&& fn) {
  type_list_detail::for_each(List{}, fn, std::make_index_sequence<List::size>{});
}

template <class List, class Fn>
constexpr bool with_type(std::size_t k, Fn&& fn) {
  return type_list_detail::with(List{}, k, fn, std::make_index_sequence<List::size>{});
}

}  // namespace demv
