# After the classic tutorials that frame a scene with rgl.viewpoint(theta = 15, phi = 20,
# zoom = 0.7): zoom is a factor on the view's extent, as RGL has read it since 0.65, so the
# whole scene shows a little magnified (the thesis's 1 + 9 * zoom made it 7.3 times and
# cut it off).
# Exercises: rgl.viewpoint(zoom =) as a factor below 1, framing spheres and lines.

set.seed(7)
x <- rnorm(40)
y <- rnorm(40)
z <- rnorm(40)
rgl.spheres(x, y, z, radius = 0.2, color = rainbow(40))
# The three axes through the origin, from the data's lowest to its highest values.
r <- range(x, y, z)
rgl.lines(c(r, 0, 0, 0, 0), c(0, 0, r, 0, 0), c(0, 0, 0, 0, r), color = "white")
rgl.viewpoint(theta = 15, phi = 20, zoom = 0.7)
