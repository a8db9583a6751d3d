# After rgl 0.64-13 man/bg.Rd (the fogtype argument) and the surface example of
# man/surface.Rd: a rippled height field seen low across its length, its far side fading
# into a grey linear fog of the background colour.
# Exercises: rgl.clear(); rgl.clear(type = "lights"); rgl.light(); rgl.bg(color =
# "gray", fogtype = "linear"); rgl.surface with y a matrix and one colour per vertex;
# rgl.viewpoint(theta = 0, phi = 20).

rgl.clear()
rgl.clear(type = "lights")
rgl.light()
rgl.bg(color = "gray", fogtype = "linear")
x <- seq(-10, 10, length.out = 60)
z <- seq(-30, 30, length.out = 120)
y <- outer(x, z, function(x, z) 1.5 * sin(sqrt(x^2 + z^2) / 1.5))
shade <- hcl.colors(64, "Blues 3", rev = TRUE)
rgl.surface(x, z, y, color = shade[cut(y, 64)])
rgl.viewpoint(theta = 0, phi = 20)
