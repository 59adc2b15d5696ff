// gr1x: explains why a GR(1) robot specification has no controller, or gives one.
// Every error is caught here, once, and mapped to an exit code (cli/common.h).
#include <CLI/CLI.hpp>
#include <array>
#include <iostream>
#include <string_view>

#include "cli/common.h"
#include "spec/source_error.h"

namespace {

using namespace gr1x::cli;

struct Registration {
    std::string_view name;  // as the function registers it
    Command (*add)(CLI::App&);
};
constexpr std::array kRegistrations{
    Registration{"parse", add_parse},   Registration{"export", add_export},
    Registration{"check", add_check},   Registration{"explain", add_explain},
    Registration{"synth", add_synth},   Registration{"counterstrategy", add_counterstrategy},
    Registration{"verify", add_verify}, Registration{"play", add_play},
    Registration{"repair", add_repair},
};

// Registers the subcommand the first argument names, or all of them when it names none (for
// the list in --help and CLI11's errors): building every subcommand's options took 1.0 M of
// the 7.7 M instructions of `gr1x check` on a robot-scale spec (docs/PERFORMANCE.md).
std::vector<Command> add_commands(CLI::App& app, int argc, char** argv) {
    std::vector<Command> out;
    for (const auto& r : kRegistrations)
        if (argc > 1 && r.name == argv[1]) out.push_back(r.add(app));
    if (out.empty())
        for (const auto& r : kRegistrations) out.push_back(r.add(app));
    return out;
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"gr1x: explicit-state GR(1) synthesis and explanations of unrealizability for robot specifications"};
    app.set_version_flag("--version", std::string("gr1x ") + GR1X_VERSION);
    app.require_subcommand(1);
    app.footer("Exit codes: 10 realizable, 20 unrealizable, 1 usage, 2 input error, 3 resource limit.");
    const std::vector<Command> commands = add_commands(app, argc, argv);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        const int code = app.exit(e);
        return code == 0 ? kOk : kUsage;
    }
    try {
        for (const auto& c : commands)
            if (c.app->parsed()) return c.run();
    } catch (const gr1x::SourceError& e) {
        std::cerr << e.what() << "\n";
        return kInputError;
    } catch (const gr1x::ResourceLimit& e) {
        std::cerr << "gr1x: resource limit: " << e.what() << "\n";
        return kResourceLimit;
    } catch (const CLI::ValidationError& e) {
        std::cerr << "gr1x: " << e.what() << "\n";
        return kUsage;
    } catch (const std::exception& e) {
        std::cerr << "gr1x: internal error: " << e.what() << "\n";
        return kInternalError;
    }
    return kUsage;
}
