// dgp-view [MESH | SCENE.json] [--script FILE --screenshot-dir DIR] [--presentation]:
// the course viewer. With --script it runs the commands headless (hidden window) and
// exits 0 when they all ran, 1 when an expect_* check failed, 2 for bad input or usage.

#include <iostream>

#include <CLI/CLI.hpp>

#include "mesh/errors.h"
#include "viewer/gl/app.h"

int main(int argc, char** argv) {
  dgp::viewer::gl::AppOptions options;
  CLI::App cli("dgp-view: the DGP Lab viewer (see src/viewer/README.md for keys and scripts)");
  cli.add_option("INPUT", options.input, "a mesh (.obj, .off, .ply) or a scene (.json)");
  cli.add_option("--script", options.script, "run these commands headless, then exit");
  cli.add_option("--screenshot-dir", options.screenshot_dir, "where `screenshot NAME.png` writes")
      ->check(CLI::ExistingDirectory);
  cli.add_flag("--presentation", options.presentation, "large fonts, high contrast, key legend");
  cli.add_flag("--hidden", options.headless, "no visible window (implied by --script)");
  cli.add_option("--width", options.width, "window width")->check(CLI::Range(64, 8192));
  cli.add_option("--height", options.height, "window height")->check(CLI::Range(64, 8192));
  CLI11_PARSE(cli, argc, argv);
  if (!options.script.empty()) options.headless = true;
  try {
    dgp::viewer::gl::App app(options);
    return app.run();
  } catch (const dgp::InvalidInput& error) {
    std::cerr << "dgp-view: " << error.what() << '\n';
    return 2;
  } catch (const dgp::IOError& error) {
    std::cerr << "dgp-view: " << error.what() << '\n';
    return 2;
  } catch (const std::exception& error) {
    std::cerr << "dgp-view: " << error.what() << '\n';
    return 1;
  }
}
