// A growable array of trivially copyable values for the solver's large tables (the
// arena's edges and moves). Unlike std::vector it grows in place: a large buffer is its
// own memory mapping and grows with mremap, so that growing neither copies the values nor
// holds the old and the new buffer at once (what --max-memory counts is what is mapped),
// and new pages are zero without being written; such a buffer asks for huge pages.
#pragma once

#include <sys/mman.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <initializer_list>
#include <new>
#include <type_traits>

#include "spec/invariant.h"

namespace gr1x {

template <class T>
class PodVector {
    static_assert(std::is_trivially_copyable_v<T>);

public:
    PodVector() = default;
    explicit PodVector(size_t n, T value = T{}) { assign(n, value); }
    PodVector(std::initializer_list<T> values) { insert(end(), values.begin(), values.end()); }
    template <class It>
    requires(!std::is_integral_v<It>) PodVector(It first, It last) { insert(end(), first, last); }
    PodVector(const PodVector& o) { insert(end(), o.begin(), o.end()); }
    PodVector(PodVector&& o) noexcept { swap(o); }
    PodVector& operator=(const PodVector& o) {
        if (this != &o) {
            clear();
            insert(end(), o.begin(), o.end());
        }
        return *this;
    }
    PodVector& operator=(PodVector&& o) noexcept {
        PodVector(std::move(o)).swap(*this);
        return *this;
    }
    ~PodVector() { release(data_, capacity_); }

    void swap(PodVector& o) noexcept {
        std::swap(data_, o.data_);
        std::swap(size_, o.size_);
        std::swap(capacity_, o.capacity_);
        std::swap(high_, o.high_);
    }

    [[nodiscard]] size_t size() const { return size_; }
    [[nodiscard]] size_t capacity() const { return capacity_; }
    [[nodiscard]] bool empty() const { return size_ == 0; }
    [[nodiscard]] T* data() { return data_; }
    [[nodiscard]] const T* data() const { return data_; }
    [[nodiscard]] T* begin() { return data_; }
    [[nodiscard]] T* end() { return data_ + size_; }
    [[nodiscard]] const T* begin() const { return data_; }
    [[nodiscard]] const T* end() const { return data_ + size_; }
    [[nodiscard]] T& operator[](size_t i) {
        GR1X_ASSERT(i < size_);
        return data_[i];
    }
    [[nodiscard]] const T& operator[](size_t i) const {
        GR1X_ASSERT(i < size_);
        return data_[i];
    }
    [[nodiscard]] T& back() { return (*this)[size_ - 1]; }
    [[nodiscard]] const T& back() const { return (*this)[size_ - 1]; }
    // The bytes it occupies: its capacity, or for a mapped buffer the pages up to its size
    // (the pages beyond were never written, so they take no memory), and up to the end of
    // the last huge page they reach.
    [[nodiscard]] uint64_t bytes() const {
        if (!mapped(capacity_)) return uint64_t{capacity_} * sizeof(T);
        const uint64_t written = page_round(std::max(size_, high_) * sizeof(T));
        const uint64_t whole = page_round(capacity_ * sizeof(T));
        return written == 0 || whole < kHugePage ? written : std::min(whole, written + kHugePage - 4096);
    }

    void push_back(T value) {
        if (size_ == capacity_) grow(size_ + 1);
        data_[size_++] = value;
    }
    // Appends [first, last) or `count` copies of `value`; only at the end.
    template <class It>
    requires(!std::is_integral_v<It>) void insert(T* at, It first, It last) {
        GR1X_ASSERT(at == end());
        (void)at;
        const auto n = static_cast<size_t>(std::distance(first, last));
        reserve(size_ + n);
        std::copy(first, last, data_ + size_);
        size_ += n;
    }
    void insert(T* at, size_t count, T value) {  // NOLINT: the std::vector signature
        GR1X_ASSERT(at == end());
        (void)at;
        reserve(size_ + count);
        std::fill(data_ + size_, data_ + size_ + count, value);
        size_ += count;
    }
    void resize(size_t n, T value = T{}) {
        if (n > size_) {
            reserve(n);
            std::fill(data_ + size_, data_ + n, value);
        }
        shrink_size(n);
    }
    void assign(size_t n, T value) {
        clear();
        resize(n, value);
    }
    void clear() { shrink_size(0); }
    // Capacity for at least n values (growing geometrically when it must grow).
    void reserve(size_t n) {
        if (n > capacity_) grow(n);
    }
    // Capacity for exactly max(n, size()) values.
    void reserve_exactly(size_t n) {
        if (n > capacity_) reallocate(n);
    }
    void shrink_to_fit() {
        if (size_ < capacity_) reallocate(size_);
    }

    friend bool operator==(const PodVector& a, const PodVector& b) {
        return a.size_ == b.size_ && std::equal(a.begin(), a.end(), b.begin());
    }

private:
    void shrink_size(size_t n) {
        high_ = std::max(high_, size_);
        size_ = n;
    }

    // Buffers of at least this many bytes are memory mappings of their own, which the
    // kernel may back with huge pages (fewer page faults and TLB misses on the arena's
    // arrays; docs/PERFORMANCE.md says how many).
    static constexpr size_t kMapped = size_t{1} << 20;
    static constexpr uint64_t kHugePage = uint64_t{1} << 21;

    void grow(size_t need) { reallocate(std::max(need, capacity_ + capacity_ / 2 + 16)); }

    static bool mapped(size_t capacity) { return capacity * sizeof(T) >= kMapped; }
    static size_t page_round(size_t bytes) { return (bytes + 4095) & ~size_t{4095}; }

    void reallocate(size_t capacity) {
        const size_t bytes = capacity * sizeof(T);
        void* p = nullptr;
        if (capacity == 0) {
            p = nullptr;
        } else if (mapped(capacity)) {
            const size_t rounded = page_round(bytes);
            capacity = rounded / sizeof(T);
            if (mapped(capacity_)) {
                p = mremap(data_, page_round(capacity_ * sizeof(T)), rounded, MREMAP_MAYMOVE);
            } else {
                p = mmap(nullptr, rounded, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
                if (p != MAP_FAILED) madvise(p, rounded, MADV_HUGEPAGE);
                if (p != MAP_FAILED && size_ > 0) std::memcpy(p, data_, std::min(size_, capacity) * sizeof(T));
                if (p != MAP_FAILED) std::free(data_);
            }
            if (p == MAP_FAILED) throw std::bad_alloc();
        } else {
            if (mapped(capacity_)) {
                p = std::malloc(bytes);
                if (p == nullptr) throw std::bad_alloc();
                std::memcpy(p, data_, std::min(size_, capacity) * sizeof(T));
                munmap(data_, page_round(capacity_ * sizeof(T)));
            } else {
                p = std::realloc(data_, bytes);
                if (p == nullptr) throw std::bad_alloc();
            }
        }
        if (capacity == 0) release(data_, capacity_);
        data_ = static_cast<T*>(p);
        capacity_ = capacity;
        size_ = std::min(size_, capacity_);
        high_ = std::min(high_, capacity_);
    }

    static void release(T* data, size_t capacity) {
        if (data == nullptr) return;
        if (mapped(capacity))
            munmap(data, page_round(capacity * sizeof(T)));
        else
            std::free(data);
    }

    T* data_ = nullptr;
    size_t size_ = 0;
    size_t capacity_ = 0;
    size_t high_ = 0;  // the largest size before the last shrink: its pages were written
};

}  // namespace gr1x
