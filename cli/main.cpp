// eom: equations of motion of robots, from the command line.
//
// Exit status: 0 on success, 2 on bad input (one line on stderr saying what
// and where), 1 on an internal error.
#include <iostream>
#include <new>

#include "commands.hpp"
#include "eom/algorithm/check.hpp"
#include "eom/io/error.hpp"

int main(int argc, char** argv) {
  CLI::App app{"eom: equations of motion of robots (D(q) qdd + C(q,qd) qd + G(q) = B u)", "eom"};
  app.set_version_flag("--version", "eom 0.1.0");
  app.require_subcommand(1);
  std::vector<eom::cli::Run> runs;
  runs.push_back(eom::cli::add_eval(app));
  runs.push_back(eom::cli::add_derive(app));
  runs.push_back(eom::cli::add_lagrange(app));
  runs.push_back(eom::cli::add_inertia(app));
  runs.push_back(eom::cli::add_jacobian(app));
  runs.push_back(eom::cli::add_transform(app));
  runs.push_back(eom::cli::add_trajectory(app));
  runs.push_back(eom::cli::add_info(app));
  runs.push_back(eom::cli::add_codegen(app));

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "eom: error: " << e.what() << " (see 'eom --help')\n";
    return 2;
  }

  try {
    for (const auto& run : runs) run();  // each runs only if its subcommand was given
  } catch (const eom::InputError& e) {
    std::cerr << e.where().str() << ": error: " << e.message() << "\n";
    return 2;
  } catch (const eom::ArgumentError& e) {
    std::cerr << "eom: error: " << e.what() << "\n";
    return 2;
  } catch (const std::bad_alloc&) {
    // exact arithmetic past its cap (expression.cpp): the input asks for a huge number
    std::cerr << "eom: error: a number in this model is too large to compute exactly\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "eom: internal error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
