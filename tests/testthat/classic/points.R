# After rgl 0.64-13 man/primitive.Rd: 1000 normal points coloured by heat.colors.
# Exercises: rgl.clear(); rgl.points with one colour per point, size = 2, lit by default.

set.seed(42)
rgl.clear()
rgl.points(rnorm(1000), rnorm(1000), rnorm(1000), color = heat.colors(1000), size = 2)
