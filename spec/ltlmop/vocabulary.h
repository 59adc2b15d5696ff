// The names a structured-English sentence may use: enabled sensors, enabled actions,
// customs and regions, each bound to its variable; plus the names that exist but cannot be
// used (disabled propositions, the boundary, obstacles) so that errors can say why.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "spec/formula.h"
#include "spec/gr1_spec.h"

namespace gr1x::ltlmop {

enum class PropKind : uint8_t { Sensor, Action, Custom, Region };

[[nodiscard]] inline bool is_robot(PropKind k) { return k != PropKind::Sensor; }
// "sensor", "action", "custom proposition", "region".
[[nodiscard]] std::string_view kind_name(PropKind k);

struct Prop {
    std::string name;
    PropKind kind = PropKind::Sensor;
    uint32_t var = 0;             // index of the variable in the spec
    std::vector<int32_t> values;  // Region: the values of the location variable (the pieces) it covers
};

class Vocabulary {
public:
    // The Enum variable whose values are the regions (set before adding regions).
    void set_location_var(uint32_t var) { location_var_ = var; }

    // Adds a usable name; returns false when the name is taken.
    bool add(Prop p);
    // A name that exists in the spec or map but cannot be used: what it is ("is a disabled
    // sensor") and how to fix a sentence that uses it.
    struct Unusable {
        std::string what;
        std::string hint;
    };
    void add_unusable(const std::string& name, Unusable why);

    [[nodiscard]] const Prop* find(std::string_view name) const;
    // Why `name` cannot be used, if it is a known unusable name.
    [[nodiscard]] std::optional<Unusable> unusable(std::string_view name) const;
    [[nodiscard]] std::vector<std::string> names() const;
    // The props of one kind, in the order they were added.
    [[nodiscard]] std::vector<const Prop*> of_kind(PropKind k) const;
    [[nodiscard]] uint32_t location_var() const { return location_var_; }

    // The proposition as a formula: the Boolean variable, or `region = r` (a disjunction
    // over the region's pieces); primed if `next`.
    [[nodiscard]] Formula formula(const Prop& p, bool next) const;
    // `region' = region`: the robot stays where it is.
    [[nodiscard]] Formula stay() const;

private:
    uint32_t location_var_ = 0;
    std::vector<Prop> props_;
    std::map<std::string, size_t, std::less<>> index_;
    std::map<std::string, Unusable, std::less<>> unusable_;
};

// Warns (in spec.warnings, at its declaration) about every sensor, action and custom
// proposition of `vocab` whose variable is not in `used`.
void warn_unused(const Vocabulary& vocab, const std::set<uint32_t>& used, Gr1Spec& spec);

}  // namespace gr1x::ltlmop
