// A variable of a GR(1) specification: who controls it and its finite domain.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "spec/source_error.h"

namespace gr1x {

enum class Player : uint8_t { Env, Sys };

// Boolean (0/1), enumerated (values are indices into `labels`, e.g. the robot's region),
// or an integer range lo..hi (slugs' `x:0...7`).
enum class VarType : uint8_t { Boolean, Enum, Integer };

// What the variable stands for in the user's world; used for reports and exports only.
enum class VarRole : uint8_t {
    Plain,     // a slugs variable
    Sensor,    // LTLMoP sensor (environment)
    Action,    // LTLMoP action (system)
    Custom,    // LTLMoP custom proposition (system)
    Memory,    // internal memory created by a macro ("after each time", "at least once")
    Location,  // the robot's region
};

struct Variable {
    std::string name;
    Player player = Player::Env;
    VarType type = VarType::Boolean;
    VarRole role = VarRole::Plain;
    int32_t lo = 0;
    int32_t hi = 1;
    std::vector<std::string> labels;  // Enum only: the name of each value lo..hi (lo == 0)
    SourcePos declared_at;

    [[nodiscard]] uint32_t domain_size() const { return static_cast<uint32_t>(hi - lo + 1); }
    [[nodiscard]] bool contains(int64_t value) const { return value >= lo && value <= hi; }
    // The value named `label` (Enum), if any.
    [[nodiscard]] std::optional<int32_t> value_of(std::string_view label) const;
    // How a value prints: the label for Enum, the number otherwise.
    [[nodiscard]] std::string value_name(int32_t value) const;

    static Variable boolean(std::string name, Player player, VarRole role = VarRole::Plain);
    static Variable integer(std::string name, Player player, int32_t lo, int32_t hi);
    static Variable enumeration(std::string name, Player player, std::vector<std::string> labels,
                                VarRole role = VarRole::Plain);
};

// The bits of an unsigned value 0..hi-lo: the smallest nb with 2^nb > hi - lo (0 when lo == hi).
[[nodiscard]] uint32_t domain_bits(int64_t lo, int64_t hi);

// The indices of the variables of `vars` that belong to `player`, in declaration order.
[[nodiscard]] std::vector<uint32_t> variables_of(const std::vector<Variable>& vars, Player player);

}  // namespace gr1x
