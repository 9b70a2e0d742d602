/**
 * @brief   What `isr convert` collects over its parallel jobs and how it writes an imported mesh:
 *          attribute ranges per element, notices once per kind, the BIN files of a mesh.
 */
#ifndef isrConvertOutput_h
#define isrConvertOutput_h

#include "isrMeshImport.h"

#include "vtkISRBinWriter.h"
#include "vtkISRScene.h"

#include <algorithm>
#include <limits>
#include <map>
#include <mutex>
#include <ostream>
#include <string>
#include <vector>

namespace isrConvertOutput
{
/// The range, smallest positive value and carrying elements of every attribute (thread-safe).
struct RangeMap
{
  std::mutex Mutex;
  std::map<std::string, std::pair<double, double>> Ranges;
  std::map<std::string, double> SmallestPositive; ///< +inf: none seen
  std::map<std::string, std::vector<std::string>> Elements;

  void Add(const std::string& element, const isrMeshImport::Attribute& attribute)
  {
    if (attribute.Values.empty())
      return; // an empty mesh has no range to contribute
    float low = std::numeric_limits<float>::infinity(), high = -low, positive = low;
    for (const float v : attribute.Values)
    {
      low = std::min(low, v);
      high = std::max(high, v);
      positive = v > 0 ? std::min(positive, v) : positive;
    }
    std::lock_guard<std::mutex> lock(this->Mutex);
    auto smallest = this->SmallestPositive.emplace(attribute.Name, positive).first;
    smallest->second = std::min<double>(smallest->second, positive);
    auto it = this->Ranges.find(attribute.Name);
    if (it == this->Ranges.end())
      this->Ranges[attribute.Name] = { low, high };
    else
      it->second = { std::min<double>(it->second.first, low), std::max<double>(it->second.second, high) };
    auto& on = this->Elements[attribute.Name];
    if (std::find(on.begin(), on.end(), element) == on.end())
      on.push_back(element);
  }
};

/// A mesh and its attribute files.
inline void WriteImported(const isrMeshImport::ImportedMesh& mesh, const std::string& path)
{
  vtkISRBinWriter::WriteMesh(path, mesh.Mesh.View());
  for (const auto& attribute : mesh.Attributes)
  {
    vtkISRBinWriter::WriteAttribute(vtkISRScene::AttributePath(path, attribute.Name), attribute.Name,
      attribute.Values.data(), attribute.Values.size());
  }
}

/// Notices of every job, printed once per kind and element: a series of a hundred steps with
/// cell data says so in one line, naming the first file and how many others.
class NoticeBoard
{
public:
  void Add(const std::string& element, const isrMeshImport::Notices& notices)
  {
    std::lock_guard<std::mutex> lock(this->Mutex);
    for (const auto& notice : notices)
    {
      auto& entry = this->Entries[{ element, notice.Kind }];
      if (entry.second++ == 0)
        entry.first = notice.Text;
    }
  }
  void Print(std::ostream& out) const
  {
    for (const auto& [key, entry] : this->Entries)
    {
      out << "isr convert: notice: " << entry.first;
      if (entry.second > 1)
        out << " (and " << entry.second - 1 << " other files of element \"" << key.first << "\")";
      out << "\n";
    }
  }

private:
  std::mutex Mutex;
  std::map<std::pair<std::string, std::string>, std::pair<std::string, int>> Entries;
};

}

#endif
