# After rgl 0.64-13 man/material.Rd (the material arguments; the page has no example):
# a row of spheres that each show one material property, and below them a quad strip in
# flat and smooth shading and a quad drawn as points.
# Exercises: rgl.material() called on its own (classic: every shape call starts again
# from the defaults, so it does not carry over); rgl.spheres with ambient =, specular =
# "black", emission =, shininess =, alpha = and lit = FALSE; rgl.quads with per-vertex
# colours and smooth = FALSE / TRUE; front = "points" with size = 4; front = "lines".

rgl.clear()
rgl.clear(type = "lights")
rgl.light()
rgl.bg(color = "#404050")
rgl.material(color = "yellow", lit = FALSE)
x <- seq(-5, 5, length.out = 6)
rgl.spheres(x[1], 2, 0, radius = 0.8)
rgl.spheres(x[2], 2, 0, radius = 0.8, color = "red", ambient = "#602020")
rgl.spheres(x[3], 2, 0, radius = 0.8, color = "red", specular = "black")
rgl.spheres(x[4], 2, 0, radius = 0.8, color = "red", emission = "#0000A0")
rgl.spheres(x[5], 2, 0, radius = 0.8, color = "red", shininess = 5)
rgl.spheres(x[6], 2, 0, radius = 0.8, color = "red", lit = FALSE)
rgl.spheres(0, 2, -1.5, radius = 3, color = "white", alpha = 0.3)

strip_x <- c(-6, -2, -2, -6)
strip_y <- c(-2, -2, 0, 0)
corner <- c("red", "green", "blue", "yellow")
rgl.quads(strip_x, strip_y, rep(0, 4), color = corner, smooth = FALSE, lit = FALSE)
rgl.quads(strip_x + 4, strip_y, rep(0, 4), color = corner, lit = FALSE)
rgl.quads(strip_x + 8, strip_y, rep(0, 4), color = "white", front = "points", size = 4,
          lit = FALSE)
rgl.quads(strip_x + 8, strip_y - 2.5, rep(0, 4), color = "orange", front = "lines",
          size = 2, lit = FALSE)
