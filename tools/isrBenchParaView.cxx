// `isr bench paraview`: runs tools/paraview/isr_bench_paraview.py in pvpython with the plugin.
#include "isrBench.h"

#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>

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
}

int isrBenchParaView(const isrBenchContext& context)
{
  // This executable's folder: build/bin or PREFIX/bin; the plugin, the shim and the script are
  // found from it, in the build tree or in the installed one.
  const fs::path self = fs::read_symlink("/proc/self/exe");
  const fs::path bin = self.parent_path(), root = bin.parent_path();
  const std::string plugin = FirstExisting({ root / "lib/paraview-5.11/plugins/ISRViewer/ISRViewer.so" },
    "the ISRViewer ParaView plugin (is it built?)");
  const std::string shim = FirstExisting({ root / "lib/libisrExpatFix.so" }, "libisrExpatFix.so");
  const std::string script =
    FirstExisting({ fs::path(ISR_SOURCE_DIR) / "tools/paraview/isr_bench_paraview.py",
                    root / "share/isr/isr_bench_paraview.py" },
      "isr_bench_paraview.py");
  // ParaView's .pvd/.vtp reader needs the Expat fix (docs/architecture.md).
  const std::string command = "LD_PRELOAD=" + Quoted(shim) + " pvpython " + Quoted(script) + " " +
                              Quoted(plugin) + " " + Quoted(self.string()) + " " +
                              Quoted(context.WorkDirectory) + " " +
                              Quoted(context.Size.empty() ? "medium" : context.Size) + " " +
                              std::to_string(context.Repeats) + " " + (context.Json ? "1" : "0");
  const int status = std::system(command.c_str());
  if (status != 0)
    throw std::runtime_error("pvpython " + script + " failed (status " + std::to_string(status) + ")");
  return 0;
}
