# After rgl 0.64-13 man/light.Rd (rgl.light's arguments; the page has no example):
# a row of white spheres and a floor under two coloured lights, one following the
# viewer (the classic default viewpoint.rel = TRUE), one fixed in the scene from the
# left with its own ambient and no specular part.
# Exercises: rgl.clear(); rgl.clear(type = "lights"); rgl.light(theta, phi, diffuse =)
# with the default viewpoint.rel; rgl.light(viewpoint.rel = FALSE, ambient =, diffuse =,
# specular =); rgl.spheres with ambient = so that the ambient light shows; rgl.quads.

rgl.clear()
rgl.clear(type = "lights")
rgl.bg(color = "#202020")
rgl.light(theta = 30, phi = 30, diffuse = "#FFB0B0")
rgl.light(theta = -90, phi = 10, viewpoint.rel = FALSE, ambient = "#303030",
          diffuse = "#5070FF", specular = "#000000")
rgl.spheres(c(-3, 0, 3), c(0, 0, 0), c(0, 0, 0), radius = 1.2, color = "white",
            ambient = "#808080")
rgl.quads(c(-5, 5, 5, -5), rep(-1.3, 4), c(3, 3, -3, -3), color = "white")
