// Reads one VTK XML PolyData file and prints its point count; exit status 1 and VTK's message
// when it cannot. Built twice, with and without isrExpatFix, so that a test can tell whether
// the Expat on this machine still needs the fix (TestExpatFix.cxx).
#include "vtkNew.h"
#include "vtkOutputWindow.h"
#include "vtkPolyData.h"
#include "vtkXMLPolyDataReader.h"

#include <iostream>

int main(int argc, char* argv[])
{
  if (argc != 2)
  {
    std::cerr << "usage: " << argv[0] << " FILE.vtp\n";
    return 2;
  }
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(argv[1]);
  reader->Update();
  if (reader->GetErrorCode() != 0 || !reader->GetOutput() || reader->GetOutput()->GetNumberOfPoints() == 0)
  {
    std::cerr << argv[1] << ": not read\n";
    return 1;
  }
  std::cout << reader->GetOutput()->GetNumberOfPoints() << "\n";
  return 0;
}
