// gr1x: explains why a GR(1) robot specification has no controller, or gives one.
// Every error is caught here, once, and mapped to an exit code (cli/common.h).
#include <CLI/CLI.hpp>
#include <iostream>

#include "cli/common.h"
#include "spec/source_error.h"

int main(int argc, char** argv) {
    using namespace gr1x::cli;
    CLI::App app{"gr1x: explicit-state GR(1) synthesis and explanations of unrealizability for robot specifications"};
    app.set_version_flag("--version", std::string("gr1x ") + GR1X_VERSION);
    app.require_subcommand(1);
    app.footer("Exit codes: 10 realizable, 20 unrealizable, 1 usage, 2 input error, 3 resource limit.");
    std::vector<Command> commands;
    for (auto add :
         {add_parse, add_export, add_check, add_explain, add_synth, add_counterstrategy, add_verify, add_play, add_repair})
        commands.push_back(add(app));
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
