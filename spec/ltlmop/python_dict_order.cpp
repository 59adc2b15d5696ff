#include "spec/ltlmop/python_dict_order.h"

namespace gr1x::ltlmop {

namespace {

constexpr size_t kMinSize = 8;
constexpr unsigned kPerturbShift = 5;

}  // namespace

uint64_t python2_str_hash(std::string_view s) {
    if (s.empty()) return 0;
    uint64_t x = static_cast<uint64_t>(static_cast<unsigned char>(s[0])) << 7;
    for (const char c : s) x = (1000003 * x) ^ static_cast<unsigned char>(c);
    x ^= s.size();
    if (x == ~uint64_t{0}) x = ~uint64_t{1};  // -1 is reserved: it becomes -2
    return x;
}

PythonDictOrder::PythonDictOrder() : table_(kMinSize) {}

size_t PythonDictOrder::lookup(std::string_view key, uint64_t hash) const {
    const uint64_t mask = table_.size() - 1;
    uint64_t i = hash & mask;
    size_t free = table_.size();
    for (uint64_t perturb = hash;; perturb >>= kPerturbShift) {
        const Slot& s = table_[i & mask];
        if (s.state == Slot::State::Empty) return free < table_.size() ? free : static_cast<size_t>(i & mask);
        if (s.state == Slot::State::Used && s.hash == hash && s.key == key) return static_cast<size_t>(i & mask);
        if (s.state == Slot::State::Dummy && free == table_.size()) free = static_cast<size_t>(i & mask);
        i = (i << 2) + i + perturb + 1;
    }
}

void PythonDictOrder::insert(std::string_view key) {
    const uint64_t hash = python2_str_hash(key);
    Slot& s = table_[lookup(key, hash)];
    if (s.state == Slot::State::Used) return;
    if (s.state == Slot::State::Empty) ++fill_;
    s = Slot{std::string(key), hash, Slot::State::Used};
    ++used_;
    if (fill_ * 3 >= table_.size() * 2) resize(4 * used_);
}

void PythonDictOrder::erase(std::string_view key) {
    Slot& s = table_[lookup(key, python2_str_hash(key))];
    if (s.state != Slot::State::Used) return;
    s.state = Slot::State::Dummy;
    --used_;
}

void PythonDictOrder::resize(size_t min_used) {
    size_t size = kMinSize;
    while (size <= min_used) size <<= 1;
    std::vector<Slot> old = std::move(table_);
    table_.assign(size, Slot{});
    fill_ = used_ = 0;
    const uint64_t mask = size - 1;
    for (Slot& s : old) {
        if (s.state != Slot::State::Used) continue;
        uint64_t i = s.hash & mask;
        for (uint64_t perturb = s.hash; table_[i & mask].state != Slot::State::Empty; perturb >>= kPerturbShift)
            i = (i << 2) + i + perturb + 1;
        table_[i & mask] = std::move(s);
        ++fill_;
        ++used_;
    }
}

std::vector<std::string> PythonDictOrder::keys() const {
    std::vector<std::string> out;
    for (const Slot& s : table_)
        if (s.state == Slot::State::Used) out.push_back(s.key);
    return out;
}

}  // namespace gr1x::ltlmop
