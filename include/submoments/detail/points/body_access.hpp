// SPDX-License-Identifier: MIT
#pragma once
// Many bodies at once, for the batch calls (batch.hpp): a contiguous range whose elements are
// point ranges (each one body), or bodies of equal size stored back to back as interleaved
// coordinates (interleaved_bodies, the layout of an array of shape (bodies, n, 2)).

#include <cstddef>
#include <type_traits>
#include <utility>

#include "point_access.hpp"

namespace submoments::detail {

/// `count` bodies of `n` points each, body i at xy[2 n i .. 2 n (i + 1)).
template <class T>
class interleaved_body_list {
public:
    interleaved_body_list(const T* xy, std::size_t count, std::size_t n) : xy_(xy), count_(count), n_(n) {}
    std::size_t size() const { return count_; }
    interleaved_points<T> operator[](std::size_t i) const { return {xy_ + 2 * n_ * i, n_}; }

private:
    const T* xy_;
    std::size_t count_;
    std::size_t n_;
};

/// Access to the bodies of a batch: size() and body(i), a point range.
template <class Bodies, class = void>
struct body_access {
    static constexpr bool supported = is_curve_range<Bodies>;
    explicit body_access(const Bodies& b) : data_(std::data(b)), size_(std::size(b)) {}
    std::size_t size() const { return size_; }
    const typename range_element<Bodies>::type& body(std::size_t i) const { return data_[i]; }

private:
    const typename range_element<Bodies>::type* data_;
    std::size_t size_;
};

template <class T>
struct body_access<interleaved_body_list<T>, void> {
    static constexpr bool supported = true;
    explicit body_access(const interleaved_body_list<T>& b) : bodies_(b) {}
    std::size_t size() const { return bodies_.size(); }
    interleaved_points<T> body(std::size_t i) const { return bodies_[i]; }

private:
    interleaved_body_list<T> bodies_;
};

/// The coordinate type of the bodies.
template <class Bodies>
struct body_coordinate {
    using type = coordinate_t<Bodies>;
};
template <class T>
struct body_coordinate<interleaved_body_list<T>> {
    using type = T;
};

template <class Bodies>
constexpr void check_bodies() {
    static_assert(body_access<Bodies>::supported,
                  "submoments: the bodies of a batch are a contiguous range of point ranges (one per body), or "
                  "submoments::interleaved_bodies(xy, count, n)");
}

}  // namespace submoments::detail
