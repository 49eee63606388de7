// SPDX-License-Identifier: MIT
#pragma once
// Uniform access to the face ranges of the surface functions: a contiguous range of contiguous
// ranges of integers, or the flat views of mesh.hpp. for_each_face(visit) calls
// visit(f, corners, count) for every face in order, `corners` pointing at its `count` indices.

#include <array>  // std::data, std::size
#include <cstddef>
#include <type_traits>
#include <utility>

#include "../../mesh.hpp"
#include "vertex_access.hpp"

namespace submoments::detail {

template <class I>
inline constexpr bool is_index_type = std::is_integral_v<I> && !std::is_same_v<I, bool>;

template <class Faces, class = void>
struct face_access {
    static constexpr bool supported = false;
};

// A contiguous range of faces, each a contiguous range of indices.
template <class Faces>
struct face_access<Faces, std::enable_if_t<is_index_type<typename contiguous_element<
                              typename contiguous_element<Faces>::type>::type>>> {
    static constexpr bool supported = true;
    using face = typename contiguous_element<Faces>::type;
    using index_type = typename contiguous_element<face>::type;

    explicit face_access(const Faces& faces) : data_(std::data(faces)), size_(std::size(faces)) {}
    std::size_t size() const { return size_; }

    template <class Visit>
    bool for_each_face(Visit&& visit) const {
        for (std::size_t f = 0; f < size_; ++f) {
            const face& corners = data_[f];
            if (!visit(f, std::data(corners), static_cast<std::size_t>(std::size(corners)), false)) return false;
        }
        return true;
    }

private:
    const face* data_;
    std::size_t size_;
};

template <class Index, class Size>
struct face_access<face_list<Index, Size>, void> {
    static constexpr bool supported = is_index_type<Index> && is_index_type<Size>;
    using index_type = Index;

    explicit face_access(const face_list<Index, Size>& faces) : faces_(faces) {}
    std::size_t size() const { return faces_.size(); }

    // A negative size is passed on as "negative" (count 0), so that it reads as a face with too
    // few corners, and nothing is read for it.
    template <class Visit>
    bool for_each_face(Visit&& visit) const {
        std::size_t offset = 0;
        for (std::size_t f = 0; f < faces_.size(); ++f) {
            const Size s = faces_.sizes()[f];
            bool negative = false;
            if constexpr (std::is_signed_v<Size>) negative = s < 0;
            const std::size_t count = negative ? 0 : static_cast<std::size_t>(s);
            if (!visit(f, faces_.indices() + offset, count, negative)) return false;
            offset += count;
        }
        return true;
    }

private:
    face_list<Index, Size> faces_;
};

template <class Index>
struct face_access<uniform_face_list<Index>, void> {
    static constexpr bool supported = is_index_type<Index>;
    using index_type = Index;

    explicit face_access(const uniform_face_list<Index>& faces) : faces_(faces) {}
    std::size_t size() const { return faces_.size(); }

    template <class Visit>
    bool for_each_face(Visit&& visit) const {
        for (std::size_t f = 0; f < faces_.size(); ++f)
            if (!visit(f, faces_.indices() + f * faces_.corners(), faces_.corners(), false)) return false;
        return true;
    }

private:
    uniform_face_list<Index> faces_;
};

template <class Faces>
constexpr void check_face_range() {
    static_assert(face_access<Faces>::supported,
                  "submoments: faces must be a contiguous range of contiguous ranges of integer indices "
                  "(std::vector<std::vector<int>>, std::vector<std::array<std::uint32_t, 3>>, ...), a "
                  "submoments::face_list or a submoments::uniform_face_list");
}

}  // namespace submoments::detail
