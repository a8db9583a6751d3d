# plot3d() of points: rgl's example, smaller; decorated with the bbox axes and labels.
set.seed(17)
x <- sort(rnorm(200))
y <- rnorm(200)
z <- rnorm(200) + atan2(x, y)
plot3d(x, y, z, col = rainbow(200))
