/**
 * @brief   Another process that changes files under a reader, for the tests of files that change.
 *
 * A bash loop in its own process: `operations` times it picks one of the targets and truncates
 * it in place, rewrites it in place with one of its versions (cp: truncated, then written),
 * replaces it by renaming a version over it (what ISR Viewer's writers do), or deletes it. The
 * versions of target T are the files T.v0 ... T.v(K-1), prepared by the test. Deterministic for
 * a seed (bash's RANDOM), not in its timing against the reader.
 */
#ifndef isrFileMutator_h
#define isrFileMutator_h

#include <string>
#include <vector>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

namespace isrTest
{
class FileMutator
{
public:
  FileMutator(const std::vector<std::string>& targets, int versions, int operations, unsigned seed)
  {
    std::string script = "RANDOM=" + std::to_string(seed) + "; T=(";
    for (const auto& target : targets)
      script += " '" + target + "'";
    script += " ); for ((n = 0; n < " + std::to_string(operations) +
              "; n++)); do t=${T[$((RANDOM % ${#T[@]}))]}; v=\"$t.v$((RANDOM % " + std::to_string(versions) +
              "))\"; case $((RANDOM % 5)) in "
              "0) [ -e \"$t\" ] && truncate -s -$((RANDOM % 20000 + 1)) \"$t\" ;; "
              "1) cp \"$v\" \"$t\" ;; "
              "2|3) cp \"$v\" \"$t.new\" && mv -f \"$t.new\" \"$t\" ;; "
              "4) rm -f \"$t\" ;; esac; done; true";
    this->Script = script;
    this->Child = ::fork();
    if (this->Child == 0)
    {
      const char* argv[] = { "/bin/bash", "-c", this->Script.c_str(), nullptr };
      ::execv("/bin/bash", const_cast<char* const*>(argv));
      ::_exit(127);
    }
  }
  FileMutator(const FileMutator&) = delete;
  FileMutator& operator=(const FileMutator&) = delete;
  ~FileMutator()
  {
    if (this->Child > 0 && this->Running())
    {
      ::kill(this->Child, SIGKILL);
      this->Wait();
    }
  }

  bool Running()
  {
    if (this->Child <= 0 || this->Status >= 0)
      return false;
    int status = 0;
    if (::waitpid(this->Child, &status, WNOHANG) == this->Child)
      this->Status = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    return this->Status < 0;
  }

  /// The loop's exit status (0 when it ran to the end).
  int Wait()
  {
    if (this->Child > 0 && this->Status < 0)
    {
      int status = 0;
      ::waitpid(this->Child, &status, 0);
      this->Status = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    }
    return this->Status;
  }

private:
  std::string Script;
  pid_t Child = -1;
  int Status = -1;
};
}

#endif
