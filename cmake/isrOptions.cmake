# Generates vtkISROptionSchema.h from the option schema (vtkISR/isrOptions.json) at configure
# time: one table of every option (name, type, value syntax, help, unit, scope, setting,
# default, range, choices, ParaView property) and, per option, its default and range as
# constants for the code that clamps or initialises with them. Editing the JSON re-runs CMake.
function(isr_generate_option_schema json_file header_file)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${json_file}")
  file(READ "${json_file}" json)
  string(JSON count LENGTH "${json}" options)
  math(EXPR last "${count} - 1")
  set(table "")
  set(constants "")
  set(kinds bool Bool int Int double Double string String enum Enum custom Custom)
  foreach(i RANGE ${last})
    string(JSON name GET "${json}" options ${i} name)
    string(JSON type GET "${json}" options ${i} type)
    string(JSON scope GET "${json}" options ${i} scope)
    string(JSON help GET "${json}" options ${i} help)
    foreach(key value unit setting repeatable default min max)
      string(JSON ${key} ERROR_VARIABLE missing GET "${json}" options ${i} ${key})
      if(missing)
        set(${key} "")
      endif()
    endforeach()
    string(JSON pv_property ERROR_VARIABLE missing GET "${json}" options ${i} paraview property)
    if(missing)
      set(pv_property "")
    endif()
    string(JSON pv_default ERROR_VARIABLE missing GET "${json}" options ${i} paraview default)
    if(missing)
      set(pv_default "${default}")
    endif()
    set(choices "")
    string(JSON choice_count ERROR_VARIABLE missing LENGTH "${json}" options ${i} choices)
    if(NOT missing AND choice_count GREATER 0)
      math(EXPR choice_last "${choice_count} - 1")
      foreach(c RANGE ${choice_last})
        string(JSON choice GET "${json}" options ${i} choices ${c})
        if(choices STREQUAL "")
          set(choices "${choice}")
        else()
          set(choices "${choices},${choice}")
        endif()
      endforeach()
    endif()

    list(FIND kinds "${type}" kind_index)
    if(kind_index LESS 0)
      message(FATAL_ERROR "${json_file}: option \"${name}\": unknown type \"${type}\"")
    endif()
    math(EXPR kind_index "${kind_index} + 1")
    list(GET kinds ${kind_index} kind)
    string(SUBSTRING "${scope}" 0 1 first)
    string(TOUPPER "${first}" first)
    string(SUBSTRING "${scope}" 1 -1 rest)
    set(where "${first}${rest}")

    # Numbers for the table: booleans as 0/1, strings have DefaultText instead.
    set(number_default 0)
    set(number_pv_default 0)
    set(default_text "")
    if(type STREQUAL "bool")
      if(default)
        set(number_default 1)
      endif()
      if(pv_default)
        set(number_pv_default 1)
      endif()
    elseif(type STREQUAL "int" OR type STREQUAL "double")
      set(number_default "${default}")
      set(number_pv_default "${pv_default}")
    elseif(type STREQUAL "enum")
      # Enums: the numbers are the positions of the defaults among the choices (a ParaView
      # property's EnumerationDomain values, in the order of the choices).
      set(default_text "${default}")
      string(REPLACE "," ";" choice_list "${choices}")
      list(FIND choice_list "${default}" number_default)
      list(FIND choice_list "${pv_default}" number_pv_default)
      if(number_default LESS 0 OR number_pv_default LESS 0)
        message(FATAL_ERROR "${json_file}: option \"${name}\": default not among the choices")
      endif()
    else()
      set(default_text "${default}")
    endif()
    if(min STREQUAL "")
      set(min 0)
    endif()
    if(max STREQUAL "")
      set(max 0)
    endif()
    set(setting_flag false)
    if(setting)
      set(setting_flag true)
    endif()
    set(repeatable_flag false)
    if(repeatable)
      set(repeatable_flag true)
    endif()
    foreach(text help value unit default_text choices)
      string(REPLACE "\\" "\\\\" ${text} "${${text}}")
      string(REPLACE "\"" "\\\"" ${text} "${${text}}")
    endforeach()
    string(APPEND table
      "  { \"${name}\", Type::${kind}, \"${value}\", \"${help}\", \"${unit}\", Scope::${where}, ${setting_flag},\n"
      "    ${number_default}, ${min}, ${max}, \"${default_text}\", \"${choices}\", \"${pv_property}\", ${number_pv_default},\n"
      "    ${repeatable_flag} },\n")

    string(REPLACE "-" "_" identifier "${name}")
    if(type STREQUAL "bool")
      string(APPEND constants "namespace ${identifier}\n{\ninline constexpr bool Default = ${number_default};\n"
        "inline constexpr bool ParaViewDefault = ${number_pv_default};\n}\n")
    elseif(type STREQUAL "int")
      string(APPEND constants "namespace ${identifier}\n{\ninline constexpr int Default = ${default};\n"
        "inline constexpr int Minimum = ${min};\ninline constexpr int Maximum = ${max};\n}\n")
    elseif(type STREQUAL "double")
      string(APPEND constants "namespace ${identifier}\n{\ninline constexpr double Default = ${default};\n"
        "inline constexpr double Minimum = ${min};\ninline constexpr double Maximum = ${max};\n}\n")
    elseif(type STREQUAL "enum")
      string(APPEND constants "namespace ${identifier}\n{\ninline constexpr const char* Default = \"${default_text}\";\n"
        "inline constexpr int DefaultIndex = ${number_default};\n}\n")
    elseif(type STREQUAL "string")
      string(APPEND constants "namespace ${identifier}\n{\ninline constexpr const char* Default = \"${default_text}\";\n}\n")
    endif()
  endforeach()

  set(content "// Generated by cmake/isrOptions.cmake from vtkISR/isrOptions.json: edit that file.
#ifndef vtkISROptionSchema_h
#define vtkISROptionSchema_h

namespace vtkISROptionSchema
{
enum class Type
{
  Bool,
  Int,
  Double,
  String,
  Enum,
  Custom
};

enum class Scope
{
  Reader,
  View,
  Pass,
  App
};

struct Option
{
  const char* Name;  ///< command-line name without \"--\", and the settings key
  Type Kind;
  const char* Value; ///< value syntax in the help (\"\" for booleans)
  const char* Help;
  const char* Unit;  ///< \"\" when the value has none
  Scope Where;
  bool Setting;      ///< persisted by isr-viewer
  double Default;    ///< bool, int and double options
  double Minimum;    ///< int and double options
  double Maximum;
  const char* DefaultText; ///< string and enum options
  const char* Choices;     ///< enum options: comma-separated
  const char* ParaViewProperty; ///< \"\" when ParaView has no such property
  double ParaViewDefault;       ///< the property's default (bool, int, double)
  bool Repeatable; ///< may be given more than once on the command line
};

inline constexpr Option Options[] = {
${table}};
inline constexpr int Count = ${count};

${constants}}

#endif
")
  # Written only when it changes, so that a re-configure rebuilds nothing.
  if(EXISTS "${header_file}")
    file(READ "${header_file}" previous)
  else()
    set(previous "")
  endif()
  if(NOT previous STREQUAL content)
    file(WRITE "${header_file}" "${content}")
  endif()
endfunction()
