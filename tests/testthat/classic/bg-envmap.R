# After rgl 0.64-13 man/bg.Rd, "an environmental sphere with a nice texture": an evening
# sky painted on the background sphere, seen from inside, around a textured globe.
# Exercises: rgl.clear(); rgl.bg(sphere = TRUE, texture = , back = "filled") (the
# classic spelling of "fill"); rgl.spheres with texture = (a world map) and color =
# "white"; rgl.viewpoint(theta, phi).

rgl.clear()
rgl.bg(sphere = TRUE, texture = file.path(texture_dir, "sunsleep.png"), back = "filled")
rgl.spheres(0, 0, 0, radius = 1, color = "white",
            texture = file.path(texture_dir, "world.png"))
rgl.viewpoint(theta = 30, phi = 10)
