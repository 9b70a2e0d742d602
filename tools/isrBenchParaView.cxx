// `isr bench paraview` and `isr bench export`, and the ParaView half of `isr bench probe`: pvpython scripts
// (tools/paraview) with the plugin.
#include "isrBench.h"

#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include <unistd.h>

namespace
{
namespace fs = std::filesystem;

std::string Quoted(const std::string& text)
{
  std::string quoted = "'";
  for (const char c : text)
    quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

/// The first of the candidates that exists.
std::string FirstExisting(const std::vector<fs::path>& candidates, const std::string& what)
{
  for (const auto& candidate : candidates)
    if (fs::exists(candidate))
      return candidate.string();
  std::string tried;
  for (const auto& candidate : candidates)
    tried += "\n  " + candidate.string();
  throw std::runtime_error("cannot find " + what + "; looked for:" + tried);
}

/// Runs tools/paraview/SCRIPT in pvpython with the plugin: PLUGIN ISR WORKDIR SIZE REPEATS JSON
/// EXTRA... (the suites' scripts print their figures themselves).
int RunParaViewScript(
  const isrBenchContext& context, const std::string& scriptName, const std::vector<std::string>& extra)
{
  // This executable's folder: build/bin or PREFIX/bin; the plugin, the shim and the script are
  // found from it, in the build tree or in the installed one.
  const fs::path self = fs::read_symlink("/proc/self/exe");
  const fs::path bin = self.parent_path(), root = bin.parent_path();
  const std::string plugin = FirstExisting({ root / "lib/paraview-5.11/plugins/ISRViewer/ISRViewer.so" },
    "the ISRViewer ParaView plugin (is it built?)");
  const std::string shim = FirstExisting({ root / "lib/libisrExpatFix.so" }, "libisrExpatFix.so");
  const std::string script = FirstExisting(
    { fs::path(ISR_SOURCE_DIR) / "tools/paraview" / scriptName, root / "share/isr" / scriptName },
    scriptName);
  // ParaView's .pvd/.vtp reader needs the Expat fix (docs/architecture.md).
  std::string command = "LD_PRELOAD=" + Quoted(shim) + " pvpython " + Quoted(script) + " " + Quoted(plugin) +
                        " " + Quoted(self.string()) + " " + Quoted(context.WorkDirectory) + " " +
                        Quoted(context.Size.empty() ? "medium" : context.Size) + " " +
                        std::to_string(context.Repeats) + " " + (context.Json ? "1" : "0");
  for (const auto& argument : extra)
    command += " " + Quoted(argument);
  const int status = std::system(command.c_str());
  if (status != 0)
    throw std::runtime_error("pvpython " + script + " failed (status " + std::to_string(status) + ")");
  return 0;
}
}

int isrBenchParaView(const isrBenchContext& context)
{
  return RunParaViewScript(context, "isr_bench_paraview.py", {});
}

int isrBenchExport(const isrBenchContext& context)
{
  const fs::path bin = fs::read_symlink("/proc/self/exe").parent_path();
  const fs::path viewer = bin / "isr-viewer";
  if (!fs::exists(viewer))
    throw std::runtime_error("cannot find isr-viewer beside " + bin.string());
  return RunParaViewScript(context, "isr_bench_export.py", { viewer.string() });
}

int isrRunParaViewBenchScript(
  const isrBenchContext& context, const std::string& script, const std::vector<std::string>& extra)
{
  return RunParaViewScript(context, script, extra);
}
