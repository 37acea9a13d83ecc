#pragma once
/// \file
/// \brief `OneOf<Models...>`: a value of one of a closed set of model types. With several types
/// it is a `std::variant`; with one it is that type itself, so a statically composed simulator
/// keeps no dispatch; with none it is `NoModel`. `model_if` and `visit_model` work on all three.

#include <concepts>
#include <type_traits>
#include <variant>

#include <boost/hana/append.hpp>
#include <boost/hana/bool.hpp>
#include <boost/hana/contains.hpp>
#include <boost/hana/fold_left.hpp>
#include <boost/hana/remove_if.hpp>
#include <boost/hana/size.hpp>
#include <boost/hana/tuple.hpp>
#include <boost/hana/type.hpp>
#include <boost/hana/unpack.hpp>

namespace post {

/// \brief The value of an empty set of models: a model set that lists none of a kind.
struct NoModel {
  friend bool operator==(NoModel, NoModel) { return true; }
};

namespace detail {

template <class... Models>
struct one_of {
  using type = std::variant<Models...>;
};
template <class Model>
struct one_of<Model> {
  using type = Model;
};
template <>
struct one_of<> {
  using type = NoModel;
};

template <class Any>
struct model_types {
  static constexpr auto value = boost::hana::tuple_t<Any>;
};
template <class... Models>
struct model_types<std::variant<Models...>> {
  static constexpr auto value = boost::hana::tuple_t<Models...>;
};
template <>
struct model_types<NoModel> {
  static constexpr auto value = boost::hana::tuple_t<>;
};

/// The types of `types` (a Hana tuple of types) without repetitions, the first of each kept.
constexpr auto unique_types(auto types) {
  namespace hana = boost::hana;
  return hana::fold_left(types, hana::tuple_t<>, [](auto kept, auto type) {
    if constexpr (decltype(hana::contains(kept, type))::value) {
      return kept;
    } else {
      return hana::append(kept, type);
    }
  });
}

/// The types of `types` but `Excluded`.
template <class Excluded>
constexpr auto without(auto types) {
  namespace hana = boost::hana;
  return hana::remove_if(types,
                         [](auto type) { return hana::bool_c<std::same_as<typename decltype(type)::type, Excluded>>; });
}

}  // namespace detail

/// \brief One of `Models` (listed once each): `std::variant<Models...>`, the model itself when
/// there is one, or `NoModel` when there are none.
template <class... Models>
using OneOf = typename decltype(boost::hana::unpack(detail::unique_types(boost::hana::tuple_t<Models...>),
                                                    boost::hana::template_<detail::one_of>))::type::type;

/// \brief True when a value of `Any` (a `OneOf`) can hold a `Model`.
template <class Any, class Model>
inline constexpr bool can_hold =
    decltype(boost::hana::contains(detail::model_types<Any>::value, boost::hana::type_c<Model>))::value;

/// \brief The `Model` that `any` holds, or null. Known at compile time where `Any` is the model
/// itself or cannot hold it.
template <class Model, class Any>
const Model* model_if(const Any& any) {
  if constexpr (std::same_as<Any, Model>) {
    return &any;
  } else if constexpr (can_hold<Any, Model>) {
    return std::get_if<Model>(&any);
  } else {
    return nullptr;
  }
}

template <class Model, class Any>
Model* model_if(Any& any) {
  return const_cast<Model*>(model_if<Model>(std::as_const(any)));
}

/// \brief `visitor(model)` for the model `any` holds.
template <class Visitor, class Any>
decltype(auto) visit_model(Visitor&& visitor, Any&& any) {
  if constexpr (std::same_as<std::remove_cvref_t<Any>, NoModel>) {
    static_assert(!std::same_as<std::remove_cvref_t<Any>, NoModel>, "an empty model set holds no model to visit");
  } else if constexpr (decltype(boost::hana::size(detail::model_types<std::remove_cvref_t<Any>>::value))::value > 1) {
    return std::visit(std::forward<Visitor>(visitor), std::forward<Any>(any));
  } else {
    return std::forward<Visitor>(visitor)(std::forward<Any>(any));
  }
}

}  // namespace post
