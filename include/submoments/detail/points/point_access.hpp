// SPDX-License-Identifier: MIT
#pragma once
// Uniform access to the point ranges the public functions accept.
//
// point_access<R> turns a range into (size, x(i), y(i)) with coordinate type `value_type`.
// Supported here: contiguous ranges (anything with std::data and std::size) whose elements
// are std::array<T, 2>, have data members x and y, or accessors x() and y(); and interleaved
// points (interleaved(xy, n) of points.hpp).
// eigen.hpp adds 2xN Eigen matrices by specialising point_access.

#include <array>  // also declares std::data and std::size, without <iterator>'s streams
#include <cstddef>
#include <type_traits>
#include <utility>

namespace submoments::detail {

template <class E, class = void>
struct has_xy : std::false_type {};
template <class E>
struct has_xy<E, std::void_t<decltype(std::declval<const E&>().x), decltype(std::declval<const E&>().y)>>
    : std::true_type {};

// Elements with accessor functions x() and y() (Eigen::Vector2d, QPointF, ...).
template <class E, class = void>
struct has_xy_functions : std::false_type {};
template <class E>
struct has_xy_functions<E, std::void_t<decltype(std::declval<const E&>().x()), decltype(std::declval<const E&>().y())>>
    : std::true_type {};

template <class E>
struct is_std_array2 : std::false_type {};
template <class T>
struct is_std_array2<std::array<T, 2>> : std::true_type {};

// The coordinate type of one point element; void when E is not a point.
template <class E, class = void>
struct coordinate_of {
    using type = void;
};
template <class T>
struct coordinate_of<std::array<T, 2>, void> {
    using type = std::remove_cv_t<T>;
};
template <class E>
struct coordinate_of<E, std::enable_if_t<!is_std_array2<E>::value && has_xy<E>::value>> {
    using type = std::remove_cv_t<std::remove_reference_t<decltype(std::declval<const E&>().x)>>;
};
template <class E>
struct coordinate_of<E, std::enable_if_t<!is_std_array2<E>::value && !has_xy<E>::value && has_xy_functions<E>::value>> {
    using type = std::remove_cv_t<std::remove_reference_t<decltype(std::declval<const E&>().x())>>;
};

template <class R, class = void>
struct range_element {
    using type = void;
};
template <class R>
struct range_element<R, std::void_t<decltype(std::data(std::declval<const R&>())),
                                    decltype(std::size(std::declval<const R&>()))>> {
    using type = std::remove_cv_t<std::remove_pointer_t<decltype(std::data(std::declval<const R&>()))>>;
};

template <class R>
using range_coordinate = typename coordinate_of<typename range_element<R>::type>::type;

/// Access to the points of a range R; specialised for every accepted kind of range.
template <class R, class = void>
struct point_access {
    static constexpr bool supported = false;
};

// A contiguous range of points.
template <class R>
struct point_access<R, std::enable_if_t<!std::is_void_v<range_coordinate<R>>>> {
    static constexpr bool supported = true;
    using value_type = range_coordinate<R>;
    using element = typename range_element<R>::type;

    explicit point_access(const R& r) : data_(std::data(r)), size_(std::size(r)) {}
    std::size_t size() const { return size_; }
    decltype(auto) x(std::size_t i) const {
        if constexpr (is_std_array2<element>::value) {
            return (data_[i][0]);
        } else if constexpr (has_xy<element>::value) {
            return (data_[i].x);
        } else {
            return data_[i].x();
        }
    }
    decltype(auto) y(std::size_t i) const {
        if constexpr (is_std_array2<element>::value) {
            return (data_[i][1]);
        } else if constexpr (has_xy<element>::value) {
            return (data_[i].y);
        } else {
            return data_[i].y();
        }
    }

private:
    const element* data_;
    std::size_t size_;
};

/// n points stored as x0, y0, x1, y1, ...
template <class T>
class interleaved_points {
public:
    interleaved_points(const T* xy, std::size_t n) : xy_(xy), n_(n) {}
    std::size_t size() const { return n_; }
    const T& x(std::size_t i) const { return xy_[2 * i]; }
    const T& y(std::size_t i) const { return xy_[2 * i + 1]; }

private:
    const T* xy_;
    std::size_t n_;
};

template <class T>
struct point_access<interleaved_points<T>, void> : interleaved_points<T> {
    static constexpr bool supported = true;
    using value_type = T;
    explicit point_access(const interleaved_points<T>& p) : interleaved_points<T>(p) {}
};

template <class R>
inline constexpr bool is_point_range = point_access<R>::supported;

// Stands in for the coordinate type of an unsupported range, so that the public functions
// still match and their static_assert can explain. Converts from the literal 1 only.
struct unsupported_coordinate {
    template <class I, std::enable_if_t<std::is_same_v<I, int>, int> = 0>
    unsupported_coordinate(I) {}
};

/// Several closed curves at once: a contiguous range whose elements are point ranges
/// (std::vector<std::vector<b2Vec2>>, an array of spans, ...). Their moments are summed with
/// their winding, so an outer curve counter-clockwise and its holes clockwise give the region
/// with holes.
template <class R, class = void>
inline constexpr bool is_curve_range = false;
template <class R>
inline constexpr bool is_curve_range<R, std::enable_if_t<!std::is_void_v<typename range_element<R>::type>>> =
    !is_point_range<R> && is_point_range<typename range_element<R>::type>;  // points first: an Eigen
                                                                            // vector is both

template <class R, class = void>
struct coordinate_of_range {
    using type = unsupported_coordinate;
};
template <class R>
struct coordinate_of_range<R, std::enable_if_t<point_access<R>::supported>> {
    using type = typename point_access<R>::value_type;
};
template <class R>
struct coordinate_of_range<R, std::enable_if_t<is_curve_range<R>>> {
    using type = typename point_access<typename range_element<R>::type>::value_type;
};

/// The coordinate type T of a point range R, or of the curves of a curve range.
template <class R>
using coordinate_t = typename coordinate_of_range<R>::type;

template <class R>
constexpr void check_point_range() {
    static_assert(is_point_range<R> || is_curve_range<R>,
                  "submoments: points must be a contiguous range of std::array<T, 2> or of a struct "
                  "with members x and y, submoments::interleaved(xy, n), or (with "
                  "<submoments/eigen.hpp>) a 2xN Eigen matrix; or a contiguous range of such curves");
}

/// Writes (x, y) into a point element of any of the accepted kinds.
template <class E, class T>
void set_point(E& e, const T& x, const T& y) {
    if constexpr (is_std_array2<E>::value) {
        e[0] = x;
        e[1] = y;
    } else if constexpr (has_xy<E>::value) {
        e.x = x;
        e.y = y;
    } else {
        e.x() = x;
        e.y() = y;
    }
}

}  // namespace submoments::detail
