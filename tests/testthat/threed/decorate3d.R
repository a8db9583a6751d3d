# decorate3d() after low-level shapes: main title, no box faces, labels.
triangles3d(c(0, 1, 0.5), c(0, 0, 1), c(0, 0.5, 1), color = "red")
quads3d(c(0, 1, 1, 0), c(0, 0, 1, 1), 0, color = "grey70")
decorate3d(main = "A triangle", xlab = "east", ylab = "north", zlab = "up")
