#include "app/errors.h"

#include <CLI/CLI.hpp>
#include <iostream>

#include "app/params.h"
#include "gl/field.h"
#include "gl/shader.h"

namespace sf::app {

int exitCodeOf(const std::function<int()>& body) {
  try {
    return body();
  } catch (const UsageError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitUsage;
  } catch (const gl::ShaderError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitUsage;
  } catch (const gl::LimitError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitUsage;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
}

int parseCommandLine(CLI::App& cli, int argc, char** argv) {
  try {
    cli.parse(argc, argv);
    return -1;
  } catch (const CLI::CallForHelp& e) {
    return cli.exit(e);
  } catch (const CLI::ExtrasError& e) {
    // A flag it does not know: name the nearest one it does ("--headles": "--headless").
    std::vector<std::string> flags;
    for (const CLI::Option* option : cli.get_options())
      for (const auto& name : option->get_lnames()) flags.push_back("--" + name);
    std::cerr << "error: " << e.what() << "\n";
    for (const auto& given : cli.remaining())
      if (given.rfind("--", 0) == 0)
        std::cerr << given << ": did you mean " << nearest(given.substr(0, given.find('=')), flags) << "?\n";
    std::cerr << "(run with --help for the options)\n";
    return kExitUsage;
  } catch (const CLI::ParseError& e) {
    std::cerr << "error: " << e.what() << "\n(run with --help for the options)\n";
    return kExitUsage;
  }
}

}  // namespace sf::app
