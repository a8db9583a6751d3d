# After rgl 0.7x man/rgl.user2window.Rd: 100 points, and a square in the middle of the
# window (from 0.25 to 0.75 of its width and height, at depth 0.5) mapped back to user
# coordinates and drawn as line segments; the mapping is checked both ways.
# Exercises: rgl.clear(); rgl.points(lit = FALSE); rgl.projection();
# rgl.window2user(x, y, z) and rgl.user2window(x) with a matrix; rgl.lines from the
# columns of the mapped matrix.

set.seed(2222)
rgl.clear()
rgl.points(rnorm(100), rnorm(100), rnorm(100), color = "white", lit = FALSE)
projection <- rgl.projection()
square <- rgl.window2user(c(0.25, 0.25, 0.75, 0.75), c(0.25, 0.75, 0.75, 0.25), 0.5,
                          projection = projection)
back <- rgl.user2window(square, projection = projection)
stopifnot(max(abs(back[, 1:2] - cbind(c(0.25, 0.25, 0.75, 0.75),
                                      c(0.25, 0.75, 0.75, 0.25)))) < 1e-6)
edge <- c(1, 2, 2, 3, 3, 4, 4, 1)
rgl.lines(square[edge, 1], square[edge, 2], square[edge, 3], color = "yellow", lit = FALSE)
