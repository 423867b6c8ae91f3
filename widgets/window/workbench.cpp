#include "window/workbench.h"

#include <QApplication>
#include <QIcon>
#include <filesystem>
#include <iostream>

#include "elaston/view3d/force_network_view.h"
#include "pipeline/experiment.h"
#include "window/main_window.h"

// The icon compiled in from resources/icons.qrc (Q_INIT_RESOURCE must be called from the global namespace;
// calling it keeps the linker from dropping the resource from this static library).
static void initIconResources() {
  Q_INIT_RESOURCE(icons);
}

namespace elaston::window {

std::string workbenchUsage() {
  std::string presets;
  for (const auto& p : pipeline::presetNames()) presets += (presets.empty() ? "" : ", ") + p;
  return "usage: elaston [gui] [--preset NAME] [STATE.h5]\n"
         "  Opens the workbench with the preset's first sample (default: paper; presets: " +
         presets +
         "),\n"
         "  or continues the sample saved in STATE.h5.\n";
}

int runWorkbench(int argc, char** argv, const std::vector<std::string>& args) {
  WorkbenchOptions options;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--help" || a == "-h") {
      std::cout << workbenchUsage();
      return 0;
    }
    if (a == "--preset") {
      if (i + 1 >= args.size()) {
        std::cerr << "elaston gui: --preset needs a name\n" << workbenchUsage();
        return 1;
      }
      options.preset = args[++i];
      try {
        (void)pipeline::preset(options.preset);
      } catch (const std::exception& ex) {
        std::cerr << "elaston gui: " << ex.what() << "\n";
        return 1;
      }
    } else if (!a.empty() && a[0] == '-') {
      std::cerr << "elaston gui: unknown option '" << a << "'\n" << workbenchUsage();
      return 1;
    } else if (options.openPath.isEmpty()) {
      options.openPath = QString::fromStdString(a);
    } else {
      std::cerr << "elaston gui: one state file at most\n" << workbenchUsage();
      return 1;
    }
  }
  // A mistyped path is told on the command line, where it was typed (the window would open on a
  // dialog); whether the file is a state is the window's to say.
  if (!options.openPath.isEmpty()) {
    std::error_code ec;
    const std::filesystem::path p(options.openPath.toStdString());
    if (!std::filesystem::is_regular_file(p, ec)) {
      std::cerr << "elaston gui: no state file '" << p.string() << "'"
                << (std::filesystem::exists(p, ec) ? " (it is not a file)" : " (no such file)") << "\n"
                << workbenchUsage();
      return 1;
    }
  }
  view3d::ForceNetworkView::prepareApplication();
  int qargc = argc;
  QApplication app(qargc, argv);
  QApplication::setOrganizationName(QStringLiteral("Elaston"));
  QApplication::setApplicationName(QStringLiteral("Workbench"));
  QApplication::setApplicationDisplayName(QStringLiteral("Elaston Workbench"));
  initIconResources();
  QApplication::setWindowIcon(QIcon(QStringLiteral(":/icons/elaston-workbench.svg")));
  MainWindow window(options);
  window.show();
  return app.exec();
}

}  // namespace elaston::window
