# After rgl 0.64-13 man/texts.Rd (justify = "center") and its 0.7x form (adj = 0.5):
# the numbers 1 to 10 at random places in heat colours, and ten labels more centred by
# adj, around a white sphere at the origin.
# Exercises: rgl.clear(); rgl.texts(x, y, z, text = 1:10, justify = "center", color =
# heat.colors(10)); rgl.texts(..., text = , adj = 0.5, color =); rgl.spheres.

set.seed(1010)
rgl.clear()
rgl.texts(rnorm(10) * 100, rnorm(10) * 100, rnorm(10) * 100, text = 1:10,
          justify = "center", color = heat.colors(10))
rgl.texts(rnorm(10) * 100, rnorm(10) * 100, rnorm(10) * 100, text = letters[1:10],
          adj = 0.5, color = "cyan")
rgl.spheres(0, 0, 0, radius = 20, color = "white")
