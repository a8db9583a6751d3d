# After rgl 0.64-13 man/bg.Rd, "the holo-globe (inspired by star trek)": the background
# as a sphere drawn in green lines on black, here around a white lit sphere so that the
# scene has an extent.
# Exercises: rgl.clear(); rgl.bg(sphere = TRUE, color = c("black", "green"), lit = FALSE,
# back = "lines"); rgl.spheres with one radius and colour.

rgl.clear()
rgl.bg(sphere = TRUE, color = c("black", "green"), lit = FALSE, back = "lines")
rgl.spheres(0, 0, 0, radius = 1, color = "white")
