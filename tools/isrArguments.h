/**
 * @brief   Command-line parsing shared by the `isr` subcommands.
 *
 * Options are `--name value` or `--name=value`; flags are `--name`. Every subcommand declares
 * what it accepts, so a misspelt option is an error instead of being silently ignored.
 */
#ifndef isrArguments_h
#define isrArguments_h

#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

class isrArguments
{
public:
  /// `valueOptions` take a value, `flags` do not; anything else starting with "--" is an error.
  isrArguments(int argc, char** argv, const std::set<std::string>& valueOptions,
    const std::set<std::string>& flags, const std::set<std::string>& repeatable = {})
  {
    for (int i = 0; i < argc; ++i)
    {
      std::string arg = argv[i];
      if (arg.size() < 2 || arg.compare(0, 2, "--") != 0 || arg == "--")
      {
        this->Positional.push_back(arg);
        continue;
      }
      std::string name = arg.substr(2), value;
      const std::size_t equals = name.find('=');
      const bool inlineValue = equals != std::string::npos;
      if (inlineValue)
      {
        value = name.substr(equals + 1);
        name = name.substr(0, equals);
      }
      if (flags.count(name))
      {
        if (inlineValue)
          throw std::runtime_error("option --" + name + " takes no value");
        this->Flags.insert(name);
      }
      else if (valueOptions.count(name) || repeatable.count(name))
      {
        if (!inlineValue)
        {
          if (i + 1 >= argc)
            throw std::runtime_error("option --" + name + " needs a value");
          value = argv[++i];
        }
        if (!repeatable.count(name) && this->Values.count(name))
          throw std::runtime_error("option --" + name + " given twice");
        this->Values.emplace(name, value);
      }
      else
      {
        throw std::runtime_error("unknown option --" + name);
      }
    }
  }

  bool Flag(const std::string& name) const { return this->Flags.count(name) > 0; }
  bool Has(const std::string& name) const { return this->Values.count(name) > 0; }

  std::string Get(const std::string& name, const std::string& fallback = std::string()) const
  {
    const auto it = this->Values.find(name);
    return it == this->Values.end() ? fallback : it->second;
  }

  std::vector<std::string> GetAll(const std::string& name) const
  {
    std::vector<std::string> all;
    const auto range = this->Values.equal_range(name);
    for (auto it = range.first; it != range.second; ++it)
      all.push_back(it->second);
    return all;
  }

  long long GetInteger(const std::string& name, long long fallback, long long low, long long high) const
  {
    if (!this->Has(name))
      return fallback;
    const std::string text = this->Get(name);
    std::size_t used = 0;
    long long value = 0;
    try
    {
      value = std::stoll(text, &used);
    }
    catch (const std::exception&)
    {
      used = 0;
    }
    if (used != text.size() || text.empty() || value < low || value > high)
      throw std::runtime_error("option --" + name + ": \"" + text + "\" is not an integer in " +
                               std::to_string(low) + ".." + std::to_string(high));
    return value;
  }

  double GetNumber(const std::string& name, double fallback, double low, double high) const
  {
    if (!this->Has(name))
      return fallback;
    const std::string text = this->Get(name);
    std::size_t used = 0;
    double value = 0;
    try
    {
      value = std::stod(text, &used);
    }
    catch (const std::exception&)
    {
      used = 0;
    }
    if (used != text.size() || text.empty() || !(value >= low && value <= high))
      throw std::runtime_error("option --" + name + ": \"" + text + "\" is not a number in [" +
                               std::to_string(low) + ", " + std::to_string(high) + "]");
    return value;
  }

  std::vector<std::string> Positional;

private:
  std::set<std::string> Flags;
  std::multimap<std::string, std::string> Values;
};

#endif
