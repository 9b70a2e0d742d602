/**
 * @brief   A progress bar on stderr for long runs, silent when stderr is not a terminal.
 */
#ifndef isrProgress_h
#define isrProgress_h

#include <cstdio>
#include <string>
#include <unistd.h>

class isrProgress
{
public:
  explicit isrProgress(std::string label)
    : Label(std::move(label))
    , Enabled(::isatty(2) != 0)
  {
  }
  ~isrProgress()
  {
    if (this->Shown)
      std::fputc('\n', stderr);
  }

  /// `detail` follows the bar (e.g. "3/10 files").
  void operator()(double fraction, const std::string& detail = std::string())
  {
    if (!this->Enabled)
      return;
    const int width = 40;
    const int filled = static_cast<int>(fraction * width + 0.5);
    std::fprintf(stderr, "\r%s [%.*s%*s] %3d%% %s", this->Label.c_str(), filled,
      "########################################", width - filled, "", static_cast<int>(fraction * 100 + 0.5),
      detail.c_str());
    std::fflush(stderr);
    this->Shown = true;
  }

private:
  std::string Label;
  bool Enabled;
  bool Shown = false;
};

#endif
