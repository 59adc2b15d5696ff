#include "spec/ltlmop/vocabulary.h"

namespace gr1x::ltlmop {

std::string_view kind_name(PropKind k) {
    switch (k) {
        case PropKind::Sensor: return "sensor";
        case PropKind::Action: return "action";
        case PropKind::Custom: return "custom proposition";
        case PropKind::Region: return "region";
    }
    return "?";
}

bool Vocabulary::add(Prop p) {
    if (index_.count(p.name) != 0) return false;
    index_.emplace(p.name, props_.size());
    props_.push_back(std::move(p));
    return true;
}

void Vocabulary::add_unusable(const std::string& name, Unusable why) {
    if (index_.count(name) == 0) unusable_.emplace(name, std::move(why));
}

const Prop* Vocabulary::find(std::string_view name) const {
    const auto it = index_.find(name);
    return it == index_.end() ? nullptr : &props_[it->second];
}

std::optional<Vocabulary::Unusable> Vocabulary::unusable(std::string_view name) const {
    const auto it = unusable_.find(name);
    if (it == unusable_.end()) return std::nullopt;
    return it->second;
}

std::vector<std::string> Vocabulary::names() const {
    std::vector<std::string> out;
    for (const auto& p : props_) out.push_back(p.name);
    return out;
}

std::vector<const Prop*> Vocabulary::of_kind(PropKind k) const {
    std::vector<const Prop*> out;
    for (const auto& p : props_)
        if (p.kind == k) out.push_back(&p);
    return out;
}

Formula Vocabulary::formula(const Prop& p, bool next) const {
    if (p.kind == PropKind::Region) {
        std::vector<Formula> in;
        for (const int32_t v : p.values) in.push_back(Formula::equals({location_var_, next}, v));
        return Formula::disj(std::move(in));
    }
    return Formula::atom({p.var, next});
}

Formula Vocabulary::stay() const {
    return Formula::compare(LinearSum::of(VarRef{location_var_, true}), CmpOp::Eq,
                            LinearSum::of(VarRef{location_var_, false}));
}

void warn_unused(const Vocabulary& vocab, const std::set<uint32_t>& used, Gr1Spec& spec) {
    for (const PropKind k : {PropKind::Sensor, PropKind::Action, PropKind::Custom})
        for (const Prop* p : vocab.of_kind(k))
            if (used.count(p->var) == 0)
                spec.warnings.push_back(spec.variables[p->var].declared_at.to_string() +
                                        ": warning: " + std::string(kind_name(k)) + " '" + p->name + "' is never used");
}

}  // namespace gr1x::ltlmop
