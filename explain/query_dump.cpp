#include "explain/query_dump.h"

#include <filesystem>

#include "encoder/dimacs.h"
#include "spec/text_file.h"

namespace gr1x {

void dump_query(const ExplainOptions& options, const encoder::Cnf& cnf, const std::string& name,
                const std::optional<std::vector<encoder::GroupId>>& groups) {
    if (options.dump_cnf_dir.empty()) return;
    create_folder(options.dump_cnf_dir);
    encoder::DimacsQuery q;
    q.groups = groups;
    q.comments.push_back("gr1x " + name + (groups ? "" : " (all groups)"));
    encoder::write_dimacs((std::filesystem::path(options.dump_cnf_dir) / (name + ".cnf")).string(), cnf, q);
}

}  // namespace gr1x
