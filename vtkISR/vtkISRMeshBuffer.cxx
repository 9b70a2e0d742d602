#include "vtkISRMeshBuffer.h"

#include <cmath>

std::uint32_t vtkISRMeshBuffer::AddVertex(double x, double y, double z)
{
  const std::uint32_t index = this->GetVertexCount();
  this->Positions.push_back(static_cast<float>(x));
  this->Positions.push_back(static_cast<float>(y));
  this->Positions.push_back(static_cast<float>(z));
  return index;
}

void vtkISRMeshBuffer::AddTriangle(std::uint32_t a, std::uint32_t b, std::uint32_t c)
{
  this->Indices.push_back(a);
  this->Indices.push_back(b);
  this->Indices.push_back(c);
}

void vtkISRMeshBuffer::AddQuad(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d)
{
  this->AddTriangle(a, b, c);
  this->AddTriangle(a, c, d);
}

void vtkISRMeshBuffer::ComputeNormals()
{
  const std::size_t n = this->Positions.size() / 3;
  std::vector<double> sum(3 * n, 0.0);
  const float* p = this->Positions.data();
  for (std::size_t t = 0; t + 2 < this->Indices.size(); t += 3)
  {
    const std::uint32_t i0 = this->Indices[t], i1 = this->Indices[t + 1], i2 = this->Indices[t + 2];
    const double e1[3] = { p[3 * i1] - p[3 * i0], p[3 * i1 + 1] - p[3 * i0 + 1],
      p[3 * i1 + 2] - p[3 * i0 + 2] };
    const double e2[3] = { p[3 * i2] - p[3 * i0], p[3 * i2 + 1] - p[3 * i0 + 1],
      p[3 * i2 + 2] - p[3 * i0 + 2] };
    // The cross product's length is twice the area: the sum is area weighted for free.
    const double c[3] = { e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
      e1[0] * e2[1] - e1[1] * e2[0] };
    for (const std::uint32_t i : { i0, i1, i2 })
    {
      sum[3 * i] += c[0];
      sum[3 * i + 1] += c[1];
      sum[3 * i + 2] += c[2];
    }
  }
  this->Normals.resize(3 * n);
  for (std::size_t i = 0; i < n; ++i)
  {
    const double length =
      std::sqrt(sum[3 * i] * sum[3 * i] + sum[3 * i + 1] * sum[3 * i + 1] + sum[3 * i + 2] * sum[3 * i + 2]);
    if (length > 0 && std::isfinite(length))
    {
      for (int c = 0; c < 3; ++c)
        this->Normals[3 * i + c] = static_cast<float>(sum[3 * i + c] / length);
    }
    else
    {
      this->Normals[3 * i] = 0.0f;
      this->Normals[3 * i + 1] = 0.0f;
      this->Normals[3 * i + 2] = 1.0f;
    }
  }
}

void vtkISRMeshBuffer::Append(const vtkISRMeshBuffer& other)
{
  const std::uint32_t offset = this->GetVertexCount();
  this->Positions.insert(this->Positions.end(), other.Positions.begin(), other.Positions.end());
  this->Normals.insert(this->Normals.end(), other.Normals.begin(), other.Normals.end());
  this->Indices.reserve(this->Indices.size() + other.Indices.size());
  for (const std::uint32_t i : other.Indices)
  {
    this->Indices.push_back(i + offset);
  }
}

vtkISRBinWriter::MeshView vtkISRMeshBuffer::View() const
{
  vtkISRBinWriter::MeshView view;
  view.Positions = this->Positions.data();
  view.Normals = this->Normals.data();
  view.VertexCount = this->GetVertexCount();
  view.Indices = this->Indices.data();
  view.TriangleCount = this->GetTriangleCount();
  return view;
}
