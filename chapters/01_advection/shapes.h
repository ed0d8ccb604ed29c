// The dye a scene starts with: [[shape]] entries, each a function of position, so that the
// exact solution of a flow with a closed form is the same shapes read at the starting point.
#pragma once

#include <string>
#include <vector>

#include "app/scene.h"
#include "flows.h"

namespace advection {

// kind "disk" (x, y, radius), "box" (x, y, width, height), "bump" (x, y, radius: the smooth
// (1 - (r/R)^2)^2 of chapter 00's brush), "slotted_disk" (x, y, radius, slot_width, slot_top:
// Zalesak 1979, whose numbers are the defaults). Each adds `value` (default 1) where it is.
struct Shape {
  enum Kind { Disk, Box, Bump, SlottedDisk } kind = SlottedDisk;
  double x = 0.5, y = 0.75, radius = 0.15;
  double width = 0.2, height = 0.2;          // box
  double slotWidth = 0.05, slotTop = 0.85;   // slotted disk: the slot runs from the disk's bottom to slot_top
  double value = 1.0;
};

// The [[shape]] list of a scene; without one, Zalesak's slotted disk. Errors name file:line:column.
// A key the shape's kind does not read is refused (a typo), unless `alsoAllowed` names it: the
// keys a later chapter puts on its shapes and reads itself (chapter 05's u, v).
std::vector<Shape> readShapes(const sf::app::Scene& scene, const std::vector<std::string>& alsoAllowed = {});

// The sum of the shapes at a point of the domain.
double dyeAt(const std::vector<Shape>& shapes, double x, double y);
// The shapes on the cell centres of an n x n grid: the initial dye.
Grid initialDye(const std::vector<Shape>& shapes, int n);
// The exact dye at time t, where startingPoint() knows where each cell's fluid started.
bool exactDye(const std::vector<Shape>& shapes, const FlowSpec& flow, int n, double t, Grid* out);

}  // namespace advection
