# One frame of ?light3d's example (its animation at time 0.75): a point light moving
# over the volcano, fixed in the scene, with a dim viewpoint light; the lamp drawn as a
# white sphere.
data(volcano)
z <- 2 * volcano
x <- 10 * (1:nrow(z))
y <- 10 * (1:ncol(z))
zlim <- range(z)
zlen <- zlim[2] - zlim[1] + 1
colorlut <- terrain.colors(zlen)
col <- colorlut[z - zlim[1] + 1]
bg3d("gray50")
surface3d(x, y, z, color = col, back = "lines")
r <- max(y) - mean(y)
a <- pi * (0.75 - 1)
clear3d(type = "lights")
xyz <- matrix(c(r * sin(a) + mean(x), r * cos(a) + mean(y), max(z)), ncol = 3)
light3d(x = xyz, diffuse = "gray75", specular = "gray75", viewpoint.rel = FALSE)
light3d(diffuse = "gray10", specular = "gray25")
spheres3d(xyz, emission = "white", radius = 4)
