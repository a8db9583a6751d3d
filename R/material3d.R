#' The persistent material of the *3d functions
#'
#' rgl 1.x's `material3d()`: unlike [rgl.material()], whose defaults every
#' `rgl.*` call starts from, the material set here persists on its device,
#' and every `*3d` shape function ([points3d()], [spheres3d()], ...) starts
#' from it, with the material arguments of its own `...` changing only that
#' call. [open3d()] sets it from [r3dDefaults] (black, where [rgl.open()]'s
#' device starts from rgl's white); `clear3d("material")` puts it back.
#'
#' Called without arguments, `material3d()` returns the whole material as a
#' list; with names (`material3d("color")`, `material3d("color", "alpha")`)
#' the value of one or a list of several; with named values it sets them,
#' after checking all of them (a bad value is an error naming the argument,
#' and nothing changes), and returns the previous values invisibly, so that
#' `old <- material3d(color = "red"); ...; material3d(old)` restores them.
#' A list of values as the only argument works as named arguments.
#' With no device open, `material3d()` reads and sets a material kept for
#' no device and opens none (as rgl does); [open3d()] starts a new device
#' from [r3dDefaults]' material.
#'
#' @param ... Material arguments as in rgl: `color` (or `col`), `alpha`,
#'   `lit`, `ambient`, `specular`, `emission`, `shininess`, `smooth`, `front`,
#'   `back` (`"filled"`, `"lines"`, `"points"`, `"culled"`, or rglvtk's short
#'   names), `size` (point size in pixels, also of faces drawn as points;
#'   rgl's default 3), `lwd` (line width in pixels, also of faces drawn as
#'   lines, as [persp3d()]'s grid; default 1), `fog`, `texture`, `textype`, `texmipmap`,
#'   `texminfilter`, `texmagfilter`; and, as rgl draws them (see Drawing
#'   order below), `depth_test` (`"never"`, `"less"`, `"equal"`, `"lequal"`,
#'   `"greater"`, `"notequal"`, `"gequal"`, `"always"`), `depth_mask`,
#'   `blend` (two of OpenGL's blend factors, `"zero"`, `"one"`,
#'   `"src_color"`, `"one_minus_src_color"`, `"dst_color"`,
#'   `"one_minus_dst_color"`, `"src_alpha"`, `"one_minus_src_alpha"`,
#'   `"dst_alpha"`, `"one_minus_dst_alpha"`, the constant ones and
#'   `"src_alpha_saturate"`: the factors of the shape's colour and of the
#'   colour behind it) and `polygon_offset` (`glPolygonOffset()`'s factor and
#'   units; one number is used for both). `tag` (a single string) is stored
#'   with every object drawn, see [tagged3d()]. `margin` (an edge name such as
#'   `"x++"`, `""` for none) and `floating` (`TRUE`, `FALSE` or `NA`) make
#'   [text3d()] draw margin text, as [mtext3d()] does: its coordinates are
#'   then `at`, `line` and `level`. rgl's `point_antialias`,
#'   `line_antialias`, `texmode` and `texenvmap` are accepted and stored, but
#'   rglvtk does not draw with them.
#' @section Drawing order:
#' `depth_test`, `depth_mask`, `blend` and `polygon_offset` are OpenGL's
#' state around the shape's drawing, as in rgl: the depth comparison with
#' what is drawn already, whether the shape's depth is stored (as in rgl
#' 1.0.1, translucent shapes store it too unless `depth_mask = FALSE`, and
#' opaque ones store it whatever `depth_mask` says), how its
#' translucent colours mix with those behind (only translucent shapes
#' blend, as in rgl), and how far filled faces are pushed back in depth
#' (so that lines drawn on a surface, as in [persp3d()]'s first example,
#' show; its units are steps of the 32-bit depth buffer, as in rgl's
#' pictures). Text labels take `depth_test` and `blend` too. rglvtk draws
#' translucency exactly by depth peeling (see [rgl.quality()]), which
#' composites with its own operator: a subscene holding a translucent shape
#' (or a label) with another `blend`, `depth_test` or `depth_mask = FALSE`
#' draws its translucent shapes as rgl does instead: in stack order, the
#' faces of each back to front by their centres (rgl sorts the faces of all
#' shapes together), one over the other, each storing its depth unless
#' `depth_mask = FALSE` (so a face can hide the parts of later ones behind
#' it, as in rgl's pictures).
#' @section An object's material:
#' With `id`, the id of a shape, bounding box or background of the current
#' device, `material3d()` reads that object's material instead of the
#' defaults: `material3d(id = id)` the whole list, `material3d("color", id =
#' id)` one value (an object's material cannot be set: draw it again).
#' `color` and `alpha` are then what the object is drawn with: one per
#' vertex (points, lines, faces, surfaces, meshes) or per item (spheres,
#' sprites, labels), or a single value when all are the same, with alpha in
#' steps of 1/255 as it is drawn, as rgl reports them; `isTransparent` says
#' whether any is translucent. rglvtk keeps one width per object, drawn as
#' the point size of points and the line width of lines (and of faces drawn
#' as lines): it is reported as `size` or `lwd`, whichever the object drew
#' with, and the other is the current default. `point_antialias`,
#' `line_antialias`, `texenvmap`, `texmode`, `margin` and `floating`, which
#' rglvtk does not keep per object, are reported as the current defaults.
#' @param id `NULL` (the defaults), or the id of an object whose material
#'   is read; see An object's material.
#' @return See Description.
#' @seealso [open3d()], [rgl.material()]
#' @examples
#' open3d(windowRect = c(0, 0, 200, 200))
#' material3d("color")                   # "#000000" after open3d()
#' old <- material3d(color = "red", size = 6)
#' points3d(rnorm(20), rnorm(20), rnorm(20))   # red, 6 pixels
#' points3d(rnorm(20), rnorm(20), rnorm(20), color = "blue")  # blue this once
#' material3d(old)
#' material3d("color")
#' close3d()
#' @export
material3d <- function(..., id = NULL) {
  args <- list(...)
  if (length(args) == 1L && is.null(names(args)) && (is.list(args[[1]]) || is.null(args[[1]]))) {
    args <- as.list(args[[1]])
  }
  # With no device open this is the material kept for no device (device 0), as rgl's
  # material3d() reads and sets its material without opening a window.
  current <- device_state()$material
  if (!is.null(id)) {
    if (length(args) && !(is.null(names(args)) && all(vapply(args, is.character, logical(1))))) {
      stop_arg("id", "reads an object's material; it cannot be set (draw the object again)")
    }
    current <- object_material3d(id, current)
  }
  if (!length(args)) return(current)
  if (is.null(names(args)) && all(vapply(args, is.character, logical(1)))) {
    wanted <- unlist(args, use.names = FALSE)
    bad <- setdiff(wanted, names(current))
    if (length(bad)) {
      stop_arg(bad[1], sprintf("is not a material property; they are %s",
                               paste(names(current), collapse = ", ")))
    }
    return(if (length(wanted) == 1L) current[[wanted]] else current[wanted])
  }
  updated <- merge_material3d(current, args)
  set_device_state(material = updated)
  invisible(current[material3d_names(names(args))])
}

# The material of object `id` on the current device, in material3d()'s names and
# order; what rglvtk keeps per object comes from the model, the rest from
# `defaults` (the device's material3d()).
object_material3d <- function(id, defaults) {
  id <- check_count(id, "id", min = 1)
  got <- if (rgl.cur() == 0) NULL else vtk_call(rglvtk_object_material, as.integer(id))
  if (is.null(got)) {
    stop_arg("id", sprintf("is %d, which is no shape, bounding box or background of the current device", id))
  }
  styles <- c(fill = "filled", line = "lines", point = "points", cull = "culled")
  colors <- got$colors
  out <- defaults
  out$color <- grDevices::rgb(colors[1, ], colors[2, ], colors[3, ])
  out$alpha <- colors[4, ]
  for (name in c("lit", "shininess", "smooth", "fog", "textype", "texmipmap", "texminfilter",
                 "texmagfilter", "tag", "depth_test", "depth_mask", "blend", "polygon_offset")) {
    out[[name]] <- got[[name]]
  }
  for (name in c("ambient", "specular", "emission")) {
    out[[name]] <- grDevices::rgb(got[[name]][1], got[[name]][2], got[[name]][3])
  }
  out["texture"] <- list(if (nzchar(got$texture)) got$texture)
  out$front <- styles[[got$front]]
  out$back <- styles[[got$back]]
  width <- if (got$kind %in% c("lines", "abclines")) "lwd" else if (got$kind == "points") {
    "size"
  } else face_width(got$front, got$back)
  out[[width]] <- got$size
  out$isTransparent <- got$translucent
  out
}

# rgl's material names, rglvtk's defaults for them (rgl.material0's, with
# rgl's white; open3d() makes it black).
material3d_defaults <- function() {
  list(color = "#FFFFFF", alpha = 1, lit = TRUE, ambient = "#000000", specular = "#FFFFFF",
       emission = "#000000", shininess = 50, smooth = TRUE, texture = NULL, textype = "rgb",
       texmipmap = FALSE, texminfilter = "linear", texmagfilter = "linear", texenvmap = FALSE,
       front = "filled", back = "filled", size = 3, lwd = 1, fog = TRUE,
       point_antialias = FALSE, line_antialias = FALSE, depth_mask = TRUE,
       depth_test = "less", polygon_offset = c(0, 0), margin = "", floating = FALSE,
       tag = "", blend = c("src_alpha", "one_minus_src_alpha"), texmode = "modulate",
       isTransparent = FALSE)
}

# `material` with the named values of `args` (partial names, `col` for
# `color`) put in, every value checked: a bad one is an error naming it.
merge_material3d <- function(material, args) {
  if (!length(args)) return(material)
  full <- material3d_names(names(args))
  for (i in seq_along(args)) {
    value <- args[[i]]
    name <- full[i]
    if (name %in% c("color", "ambient", "specular", "emission")) {
      value <- colour_strings(value, name, single = name != "color")
    }
    # --- rgl 1.x's tag and margin text (kept apart for merges).
    if (name == "tag") value <- check_tag(value)
    if (name == "margin") {
      if (!is.character(value) || length(value) != 1L || is.na(value)) {
        stop_arg("margin", 'must be an edge name such as "x", "y+", "z--", or ""')
      }
      if (nzchar(value)) parse_edge(value, "margin")
    }
    if (name == "floating") check_flag(value, "floating", na_ok = TRUE)
    if (name == "lwd") {
      if (!is.numeric(value) || length(value) != 1L || !is.finite(value) || value <= 0) {
        stop_arg("lwd", "must be a single number greater than 0")
      }
    }
    value <- check_draw_state(name, value)
    if (is.null(value)) material[name] <- list(NULL) else material[[name]] <- value
  }
  # The values rglvtk draws with are checked by rgl.material(), which names
  # the argument.
  material_for_points(material)
  material$isTransparent <- any(material$alpha < 1)
  material
}

# The full material names of the names of a call's arguments (partial
# matching, `col` for `color`); unknown or repeated ones are errors.
material3d_names <- function(given) {
  if (!is.null(given)) given[given == "col"] <- "color"
  material_names(given, setdiff(names(material3d_defaults()), "isTransparent"))
}

# Colours as "#RRGGBB" strings (rgl reports them so), checked.
colour_strings <- function(x, name, single = FALSE) {
  rgb <- check_colors(x, name, single = single)
  grDevices::rgb(rgb[1, ], rgb[2, ], rgb[3, ])
}

# The arguments of rgl.material() for a shape drawn with `material`: points
# take `size` as their width, lines `lwd`, and faces the one their sides are
# drawn with ("faces"): rgl sets both glPointSize(size) and glLineWidth(lwd)
# for every shape, so a face drawn as lines (persp3d(front = "lines")) is
# lwd wide, not size (3 by default) wide. rgl.material() has one width for
# both (classic RGL's size); a shape with one side as points and the other as
# lines keeps size.
material_for <- function(material, width = c("faces", "size", "lwd")) {
  width <- match.arg(width)
  if (width == "faces") width <- face_width(material$front, material$back)
  c(rgl.material(color = material$color, lit = material$lit, ambient = material$ambient,
               specular = material$specular, emission = material$emission,
               shininess = material$shininess, alpha = material$alpha,
               smooth = material$smooth, texture = material$texture,
               front = material$front, back = material$back, size = material[[width]],
               fog = material$fog, textype = material$textype,
               texmipmap = material$texmipmap, texminfilter = material$texminfilter,
               texmagfilter = material$texmagfilter, tag = material$tag),
    material[c("depth_test", "depth_mask", "blend", "polygon_offset")])
}

# --- rgl's depth_test, depth_mask, blend and polygon_offset (helper "sprites"),
# drawn by src/vtk/DrawStateActor.h: the value of material property `name`
# checked (others pass through unchanged).
depth_tests <- c("never", "less", "equal", "lequal", "greater", "notequal", "gequal", "always")
blend_factors <- c("zero", "one", "src_color", "one_minus_src_color", "dst_color",
                   "one_minus_dst_color", "src_alpha", "one_minus_src_alpha", "dst_alpha",
                   "one_minus_dst_alpha", "constant_color", "one_minus_constant_color",
                   "constant_alpha", "one_minus_constant_alpha", "src_alpha_saturate")
check_draw_state <- function(name, value) {
  switch(name,
    depth_test = check_choice(value, "depth_test", depth_tests),
    depth_mask = check_flag(value, "depth_mask"),
    blend = {
      if (!is.character(value) || !length(value) %in% 1:2 || anyNA(value)) {
        stop_arg("blend", "must be one or two blend factors, e.g. c(\"src_alpha\", \"one\")")
      }
      rep_len(unname(vapply(value, function(v) check_choice(v, "blend", blend_factors), "")), 2L)
    },
    polygon_offset = {
      if (!is.numeric(value) || !length(value) %in% 1:2 || any(!is.finite(value))) {
        stop_arg("polygon_offset", "must be one or two finite numbers (factor and units)")
      }
      rep_len(as.double(value), 2L)
    },
    value)
}

material_for_points <- function(material) material_for(material, "size")

# Which of the material's widths a shape whose sides are drawn `front` and
# `back` takes (see material_for()).
face_width <- function(front, back) {
  sides <- c(check_face_style(front, "front"), check_face_style(back, "back"))
  if (any(sides == "line") && !any(sides == "point")) "lwd" else "size"
}

# The checked rgl.material() list for one *3d call: the device's persistent
# material with the call's `...` put in, for the point size or the line width.
material3d_call <- function(..., width = "faces") {
  material_for(material3d_merged(...), width)
}

# The device's persistent material with a call's `...` put in, checked.
material3d_merged <- function(...) {
  ensure_device3d()
  merge_material3d(device_state()$material, list(...))
}
