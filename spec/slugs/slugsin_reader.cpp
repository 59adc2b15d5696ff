#include "spec/slugs/slugsin_reader.h"

#include <set>

#include "spec/slugs/integer_bits.h"
#include "spec/slugs/integer_recovery.h"
#include "spec/slugs/prefix_names.h"
#include "spec/slugs/prefix_parser.h"
#include "spec/slugs/slugsin_variables.h"
#include "spec/slugs/source_lines.h"
#include "spec/text_file.h"

namespace gr1x::slugs {

namespace {

constexpr std::string_view kLimitsComment = "## Variable limits:";

// The variable (and whether primed) of a `## Variable limits: lo<=v<=hi` comment.
std::optional<VarRef> limit_comment(std::string_view text, const Gr1Spec& spec) {
    if (!text.starts_with(kLimitsComment)) return std::nullopt;
    std::string_view rest = text.substr(kLimitsComment.size());
    const size_t first = rest.find("<=");
    const size_t last = rest.rfind("<=");
    if (first == std::string_view::npos || first == last) return std::nullopt;
    std::string_view name = rest.substr(first + 2, last - first - 2);
    const bool next = name.ends_with('\'');
    if (next) name.remove_suffix(1);
    const auto var = spec.find_variable(name);
    if (!var || spec.variables[*var].type == VarType::Boolean) return std::nullopt;
    return VarRef{*var, next};
}

// True when `f` mentions only `ref` and holds for every value of its domain: a range limit,
// which gr1x's finite domains make redundant.
bool is_range_limit(const Formula& f, VarRef ref, const Variable& var) {
    for (const VarRef r : f.support())
        if (r != ref) return false;
    for (int64_t v = var.lo; v <= var.hi; ++v)
        if (!evaluate(f, [&](VarRef) { return static_cast<int32_t>(v); })) return false;
    return true;
}

class SlugsinReader {
public:
    SlugsinReader(std::string_view text, const std::string& filename)
        : filename_(filename), lines_(split_sections(text, filename, HeaderStyle::Slugsin)) {
        spec_.format = InputFormat::Slugsin;
        spec_.init = initial_semantics(text);
        spec_.source = filename;
        spec_.variables = read_slugsin_variables(lines_, filename);
    }

    Gr1Spec run() && {
        PrefixNames names(spec_.variables);
        std::optional<VarRef> pending_limit;
        for (const auto& sl : lines_) {
            if (is_variable_section(sl.section)) continue;
            if (sl.line.comment) {
                if (auto ref = limit_comment(sl.line.text, spec_)) pending_limit = ref;
                continue;
            }
            const SourcePos at{filename_, sl.line.number, sl.line.column};
            Formula f =
                parse_prefix(sl.line.text, at, [&](std::string_view t) { return names.resolve(t, sl.section); });
            const std::optional<VarRef> limit = std::exchange(pending_limit, std::nullopt);
            if (limit && is_range_limit(f, *limit, spec_.variables[limit->var])) {
                limits_.insert({*limit, sl.section});
                continue;
            }
            f = recover_integers(f, spec_.variables);
            const Part part = part_of(sl.section);
            Provenance p{
                part, Origin::User, SourcePos{filename_, sl.line.number, 1}, std::string(sl.line.text), 0, {}, {}, {}};
            spec_.part(part).push_back(Conjunct{std::move(f), std::move(p)});
        }
        warn_missing_limits();
        return std::move(spec_);
    }

private:
    // slugs lets the players pick the bit patterns above hi unless the compiler's limit lines
    // forbid them; gr1x's integer has only lo..hi.
    void warn_missing_limits() {
        for (uint32_t i = 0; i < spec_.variables.size(); ++i) {
            const Variable& v = spec_.variables[i];
            if (v.type == VarType::Boolean || fills_its_bits(v.lo, v.hi)) continue;
            const bool env = v.player == Player::Env;
            const bool init = limits_.contains({VarRef{i, false}, env ? Section::EnvInit : Section::SysInit});
            const bool trans = limits_.contains({VarRef{i, true}, env ? Section::EnvTrans : Section::SysTrans});
            if (init && trans) continue;
            spec_.warnings.push_back(v.declared_at.to_string() + ": warning: the integer '" + v.name + "' (" +
                                     std::to_string(v.lo) + "..." + std::to_string(v.hi) + ") has no '" +
                                     std::string(kLimitsComment) + "' lines in its " + (env ? "ENV" : "SYS") +
                                     "_INIT and _TRANS sections; gr1x keeps it in range, slugs would let the " +
                                     (env ? "environment" : "system") + " pick values above " + std::to_string(v.hi));
        }
    }

    std::string filename_;
    std::vector<SectionLine> lines_;
    Gr1Spec spec_;
    std::set<std::pair<VarRef, Section>> limits_;
};

}  // namespace

Gr1Spec parse_slugsin(std::string_view text, const std::string& filename) {
    return SlugsinReader(text, filename).run();
}

Gr1Spec read_slugsin(const std::string& path) {
    return parse_slugsin(read_text_file(path, SourcePos{path, 0, 0}), path);
}

}  // namespace gr1x::slugs
