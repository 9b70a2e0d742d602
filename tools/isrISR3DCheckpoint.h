/**
 * @brief   ISR3D's checkpoints (`stage<N>.<base>_<iteration>.dat`) read as the agents of an
 *          output: points with the arrays ISR3D's .vtp outputs would carry.
 *
 * AgentContainer::writeFile writes one agent a line, whitespace-separated, as each type's print
 * does (kernel/absmc/src/model3D): the type id, the position, pos0, the radius, then
 *   obstacle (6):                     drugConc wssOsi wssMax
 *   IEL (5), EEL (7), ECM (9):        drugConc wssOsi wssMax neoDist
 *   endothelium (8):                  ... neoDist age clock lengthG1 baFlag ciFlag
 *   smooth muscle cell (4):           ... neoDist age clock lengthG1 baFlag ciFlag selectedForNOFlag
 * Every field becomes a point array (pos0 of three components), NaN where the agent's type does
 * not have it, as ISR3D's getScalarByName gives. A line with another count of numbers, a type
 * that is not one of these, or a number that does not parse is an error naming the file and the
 * line: a checkpoint cut off while it is written ends in such a line. 2D runs' types (1 to 3)
 * are refused.
 */
#ifndef isrISR3DCheckpoint_h
#define isrISR3DCheckpoint_h

#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <string>

namespace isrISR3D
{
vtkSmartPointer<vtkPolyData> ReadCheckpoint(const std::string& path);
}

#endif
