// SPDX-License-Identifier: MIT
#pragma once
// Uniform access to the vertex ranges of the surface functions, as point_access.hpp does for
// the curves' points, with a z: contiguous ranges (anything with std::data and std::size) of
// std::array<T, 3>, of structs with members x, y, z, or of types with accessors x(), y(), z().

#include <array>  // also declares std::data and std::size
#include <cstddef>
#include <type_traits>
#include <utility>

namespace submoments::detail {

template <class E, class = void>
struct has_xyz_members : std::false_type {};
template <class E>
struct has_xyz_members<E, std::void_t<decltype(std::declval<const E&>().x), decltype(std::declval<const E&>().y),
                                      decltype(std::declval<const E&>().z)>> : std::true_type {};

template <class E, class = void>
struct has_xyz_functions : std::false_type {};
template <class E>
struct has_xyz_functions<E, std::void_t<decltype(std::declval<const E&>().x()), decltype(std::declval<const E&>().y()),
                                        decltype(std::declval<const E&>().z())>> : std::true_type {};

template <class E>
struct is_std_array3 : std::false_type {};
template <class T>
struct is_std_array3<std::array<T, 3>> : std::true_type {};

/// The coordinate type of one vertex element; void when E is not a vertex.
template <class E, class = void>
struct vertex_coordinate_of {
    using type = void;
};
template <class T>
struct vertex_coordinate_of<std::array<T, 3>, void> {
    using type = std::remove_cv_t<T>;
};
template <class E>
struct vertex_coordinate_of<E, std::enable_if_t<!is_std_array3<E>::value && has_xyz_members<E>::value>> {
    using type = std::remove_cv_t<std::remove_reference_t<decltype(std::declval<const E&>().x)>>;
};
template <class E>
struct vertex_coordinate_of<
    E, std::enable_if_t<!is_std_array3<E>::value && !has_xyz_members<E>::value && has_xyz_functions<E>::value>> {
    using type = std::remove_cv_t<std::remove_reference_t<decltype(std::declval<const E&>().x())>>;
};

template <class R, class = void>
struct contiguous_element {
    using type = void;
};
template <class R>
struct contiguous_element<R, std::void_t<decltype(std::data(std::declval<const R&>())),
                                         decltype(std::size(std::declval<const R&>()))>> {
    using type = std::remove_cv_t<std::remove_pointer_t<decltype(std::data(std::declval<const R&>()))>>;
};

/// The coordinate type of a vertex range R; void when R is none.
template <class R>
using vertex_coordinate_t = typename vertex_coordinate_of<typename contiguous_element<R>::type>::type;

template <class R>
inline constexpr bool is_vertex_range = !std::is_void_v<vertex_coordinate_t<R>>;

/// size(), and coordinate(i, axis) for axis 0, 1, 2, of a vertex range.
template <class R>
class vertex_access {
public:
    using value_type = vertex_coordinate_t<R>;
    using element = typename contiguous_element<R>::type;

    explicit vertex_access(const R& r) : data_(std::data(r)), size_(std::size(r)) {}
    std::size_t size() const { return size_; }

    /// A reference for arrays and members; whatever the accessors return for them.
    decltype(auto) coordinate(std::size_t i, int axis) const {
        const element& e = data_[i];
        if constexpr (is_std_array3<element>::value) {
            return (e[static_cast<std::size_t>(axis)]);
        } else if constexpr (has_xyz_members<element>::value) {
            return (axis == 0 ? e.x : axis == 1 ? e.y : e.z);
        } else {
            return axis == 0 ? e.x() : axis == 1 ? e.y() : e.z();
        }
    }

private:
    const element* data_;
    std::size_t size_;
};

template <class R>
constexpr void check_vertex_range() {
    static_assert(is_vertex_range<R>,
                  "submoments: vertices must be a contiguous range of std::array<T, 3>, of a struct with "
                  "members x, y and z, or of a type with accessors x(), y() and z()");
}

}  // namespace submoments::detail
