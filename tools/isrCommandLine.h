/**
 * @brief   Command lines of the `isr` subcommands, with CLI11 (bundled with VTK as VTK::cli11).
 *
 * Each subcommand declares its options on a CLI::App (types, ranges, choices, help), so its
 * usage text is generated from what it accepts and cannot drift; a misspelt or repeated option
 * is an error. isrParse runs the parser on the arguments after the subcommand's name.
 */
#ifndef isrCommandLine_h
#define isrCommandLine_h

#include "vtk_cli11.h"

#include <iostream>
#include <string>
#include <vector>

/// -1: parsed, go on. 0: --help was asked (usage on stdout). 2: a usage error (the message and
/// where to find the usage on stderr).
inline int isrParse(CLI::App& app, int argc, char** argv)
{
  // CLI11 takes the arguments in reverse order.
  std::vector<std::string> arguments(argv, argv + argc);
  std::reverse(arguments.begin(), arguments.end());
  try
  {
    app.parse(arguments);
  }
  catch (const CLI::CallForHelp&)
  {
    std::cout << app.help();
    return 0;
  }
  catch (const CLI::ParseError& error)
  {
    std::cerr << app.get_name() << ": " << error.what() << "\n"
              << app.get_name() << " --help shows the usage\n";
    return 2;
  }
  return -1;
}

/// The items of comma-separated lists given once or more (`--element a,b --element c`).
inline std::vector<std::string> isrSplitLists(const std::vector<std::string>& lists)
{
  std::vector<std::string> items;
  for (const auto& list : lists)
  {
    std::size_t start = 0;
    while (start <= list.size())
    {
      const std::size_t comma = std::min(list.find(',', start), list.size());
      items.push_back(list.substr(start, comma - start));
      start = comma + 1;
    }
  }
  return items;
}

#endif
