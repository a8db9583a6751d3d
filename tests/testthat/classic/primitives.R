# After rgl 0.64-13 man/primitive.Rd (rgl.points, rgl.lines, rgl.triangles, rgl.quads):
# the four primitive shapes in one small scene, a floor, a wall, a pyramid of triangles,
# axes as line segments and corner points.
# Exercises: rgl.clear(); rgl.clear(type = "lights"); rgl.light(); rgl.bg(color =);
# rgl.viewpoint(theta =, phi =);
# rgl.quads (two calls: the floor, then the wall); rgl.triangles with one colour per
# vertex; rgl.lines with col = and size = 2; rgl.points with size = 5, lit = FALSE.

rgl.clear()
rgl.clear(type = "lights")
rgl.light()
rgl.bg(color = "#d0d8e0")
# The floor, facing up.
rgl.quads(c(-2, 2, 2, -2), rep(0, 4), c(2, 2, -2, -2), color = "#808080")
# The wall behind, facing the viewer.
rgl.quads(c(-2, 2, 2, -2), c(0, 0, 2.5, 2.5), rep(-2, 4), color = "#4060c0")
# A four-sided pyramid on the floor, sides counter-clockwise seen from outside.
base_x <- c(-1, 1, 1, -1)
base_z <- c(1, 1, -1, -1)
nxt <- c(2, 3, 4, 1)
rgl.triangles(as.vector(rbind(base_x, base_x[nxt], 0)), rep(c(0, 0, 1.8), 4),
              as.vector(rbind(base_z, base_z[nxt], 0)),
              color = rep(c("orange", "orange", "yellow"), 4))
# Axes from the floor's corner, and points at the wall's top corners.
rgl.lines(c(-2, 0, -2, -2, -2, -2), c(0, 0, 0, 2, 0, 0), c(2, 2, 2, 2, 2, 0),
          col = rep(c("red", "green", "blue"), each = 2), size = 2)
rgl.points(c(-2, 2), c(2.5, 2.5), c(-2, -2), color = "black", size = 5, lit = FALSE)
rgl.viewpoint(theta = 25, phi = 30)
