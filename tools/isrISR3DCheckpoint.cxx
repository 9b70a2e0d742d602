#include "isrISR3DCheckpoint.h"

#include "vtkDoubleArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"

#include <array>
#include <charconv>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace
{
/// The fields after the radius, in the order each type prints them.
const std::vector<std::string>& FieldsOf(int type)
{
  static const std::vector<std::string> obstacle{ "drugConc", "wssOsi", "wssMax" };
  static const std::vector<std::string> cell{ "drugConc", "wssOsi", "wssMax", "neoDist" };
  static const std::vector<std::string> endothelium{ "drugConc", "wssOsi", "wssMax", "neoDist", "age",
    "clock", "lengthG1", "baFlag", "ciFlag" };
  static const std::vector<std::string> smc{ "drugConc", "wssOsi", "wssMax", "neoDist", "age", "clock",
    "lengthG1", "baFlag", "ciFlag", "selectedForNOFlag" };
  static const std::vector<std::string> none;
  switch (type)
  {
    case 4:
      return smc;
    case 5:
    case 7:
    case 9:
      return cell;
    case 6:
      return obstacle;
    case 8:
      return endothelium;
    default:
      return none;
  }
}

/// Every field name, in the order the arrays are made.
const std::vector<std::string>& AllFields()
{
  static const std::vector<std::string> all = FieldsOf(4);
  return all;
}

std::string Where(const std::string& path, std::size_t line)
{
  return path + ": line " + std::to_string(line);
}

/// The numbers of one line (from_chars: the C locale's format, nan and inf included).
std::vector<double> Numbers(const std::string& text, const std::string& path, std::size_t line)
{
  std::vector<double> numbers;
  const char* p = text.data();
  const char* end = p + text.size();
  while (true)
  {
    while (p < end && (*p == ' ' || *p == '\t' || *p == '\r'))
      ++p;
    if (p == end)
      return numbers;
    double value = 0;
    const auto result = std::from_chars(p, end, value);
    if (result.ec != std::errc() ||
        (result.ptr < end && *result.ptr != ' ' && *result.ptr != '\t' && *result.ptr != '\r'))
    {
      const char* word = p;
      while (p < end && *p != ' ' && *p != '\t')
        ++p;
      throw std::runtime_error(
        Where(path, line) + ": \"" + std::string(word, p) + "\" is not a number (not an ISR3D checkpoint?)");
    }
    numbers.push_back(value);
    p = result.ptr;
  }
}
}

vtkSmartPointer<vtkPolyData> isrISR3D::ReadCheckpoint(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw std::runtime_error(path + ": cannot be read");
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  auto makeArray = [](const std::string& name, int components)
  {
    auto array = vtkSmartPointer<vtkDoubleArray>::New();
    array->SetName(name.c_str());
    array->SetNumberOfComponents(components);
    return array;
  };
  auto radius = makeArray("radius", 1), type = makeArray("typeId", 1), pos0 = makeArray("pos0", 3);
  std::vector<vtkSmartPointer<vtkDoubleArray>> fields;
  for (const auto& name : AllFields())
    fields.push_back(makeArray(name, 1));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::string text;
  std::size_t line = 0;
  while (std::getline(in, text))
  {
    ++line;
    const std::vector<double> numbers = Numbers(text, path, line);
    if (numbers.empty())
      continue;
    const int id = numbers[0] >= 0 && numbers[0] <= 64 ? static_cast<int>(numbers[0]) : -1; // no overflow
    const std::vector<std::string>& own = FieldsOf(id);
    if (own.empty() || numbers[0] != id)
    {
      std::ostringstream type;
      type << numbers[0];
      throw std::runtime_error(
        Where(path, line) + ": agent type " + type.str() + " is not one of ISR3D's 3D types (4 to 9)");
    }
    if (numbers.size() != 8 + own.size())
      throw std::runtime_error(Where(path, line) + ": an agent of type " + std::to_string(id) + " has " +
                               std::to_string(numbers.size()) + " numbers, ISR3D writes " +
                               std::to_string(8 + own.size()) + " (a checkpoint cut off while written?)");
    points->InsertNextPoint(numbers[1], numbers[2], numbers[3]);
    pos0->InsertNextTuple(numbers.data() + 4);
    radius->InsertNextValue(numbers[7]);
    type->InsertNextValue(id);
    for (std::size_t f = 0; f < fields.size(); ++f)
      fields[f]->InsertNextValue(f < own.size() ? numbers[8 + f] : nan);
  }
  if (in.bad())
    throw std::runtime_error(path + ": cannot be read");
  if (points->GetNumberOfPoints() == 0)
    throw std::runtime_error(path + ": no agents (an empty checkpoint)");
  auto agents = vtkSmartPointer<vtkPolyData>::New();
  agents->SetPoints(points);
  vtkPointData* data = agents->GetPointData();
  data->AddArray(radius);
  data->AddArray(type);
  for (const auto& field : fields)
    data->AddArray(field);
  data->AddArray(pos0);
  return agents;
}
