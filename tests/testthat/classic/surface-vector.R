# After rgl 0.64-13 R/scene.R's rgl.surface, which takes y as any vector of
# length(x) * length(z), read as y[ix, iz] (as man/surface.Rd says, "matrix or vector"):
# a rippled sheet given as a plain vector, with a world map as texture, seen from above
# at an angle. x and z have the same length: classic rgl scaled the texture's t
# coordinate by length(x) - 1 for both directions (src/Surface.cpp, 0.64 to 0.92). The
# highlight is white on the texture, as from rgl 0.68 on (0.64 tinted it).
# Exercises: rgl.clear(); rgl.clear(type = "lights"); rgl.light(theta =, phi =);
# rgl.surface with y a plain numeric vector, color = "white", texture = ;
# rgl.viewpoint(theta = 20, phi = 45).

rgl.clear()
rgl.clear(type = "lights")
rgl.light(theta = 20, phi = 40)
x <- seq(0, 4 * pi, length.out = 30)
z <- seq(0, 2 * pi, length.out = 30)
y <- as.vector(outer(x, z, function(x, z) 0.6 * sin(x) * cos(z)))
rgl.surface(x, z, y, color = "white", texture = file.path(texture_dir, "world.png"))
rgl.viewpoint(theta = 20, phi = 45)
