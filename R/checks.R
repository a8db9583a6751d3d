# Argument checks: each names the argument and says what was wrong, and runs
# before anything is changed, so a bad call leaves devices and scenes as they
# were.

stop_arg <- function(name, what) {
  stop(sprintf("'%s' %s", name, what), call. = FALSE)
}

check_range <- function(x, name, min, max) {
  if (x < min || x > max) {
    stop_arg(name, sprintf("must be between %s and %s, not %s", format(min), format(max),
                           format(x)))
  }
}

check_count <- function(x, name, min = 1, max = .Machine$integer.max) {
  if (!is.numeric(x) || length(x) != 1L || is.na(x) || !is.finite(x) || x != round(x)) {
    stop_arg(name, "must be a single whole number")
  }
  check_range(x, name, min, max)
  as.integer(x)
}

check_flag <- function(x, name, na_ok = FALSE) {
  if (!is.logical(x) || length(x) != 1L || (!na_ok && is.na(x))) {
    stop_arg(name, if (na_ok) "must be TRUE, FALSE or NA" else "must be TRUE or FALSE")
  }
  x
}

check_string <- function(x, name) {
  if (!is.character(x) || length(x) != 1L || is.na(x) || !nzchar(x)) {
    stop_arg(name, "must be a single non-empty character string")
  }
  x
}

check_choice <- function(x, name, choices) {
  x <- check_string(x, name)
  hit <- pmatch(tolower(x), choices)
  if (is.na(hit)) {
    stop_arg(name, sprintf("must be one of %s, not \"%s\"",
                           paste0('"', choices, '"', collapse = ", "), x))
  }
  choices[hit]
}

check_number <- function(x, name, min = -Inf, max = Inf) {
  if (!is.numeric(x) || length(x) != 1L || is.na(x) || !is.finite(x)) {
    stop_arg(name, "must be a single finite number")
  }
  check_range(x, name, min, max)
  as.double(x)
}

# Colours through grDevices::col2rgb: anything R accepts. Returns a 3 x n
# matrix of components in [0, 1]. Alpha written into a colour is ignored:
# transparency comes from the separate alpha argument.
check_colors <- function(x, name, single = FALSE) {
  if (is.null(x) || length(x) == 0L) stop_arg(name, "must contain at least one colour")
  if (single && length(x) != 1L) stop_arg(name, "must be a single colour")
  if (anyNA(x)) stop_arg(name, "must not contain NA")
  if (!is.character(x) && !is.numeric(x)) {
    stop_arg(name, "must be colour names, \"#RRGGBB\" strings or palette numbers")
  }
  rgb <- tryCatch(grDevices::col2rgb(x, alpha = FALSE), error = function(e) {
    bad <- x[vapply(x, function(one) {
      inherits(try(grDevices::col2rgb(one), silent = TRUE), "try-error")
    }, logical(1))]
    stop_arg(name, sprintf("contains an unknown colour: %s",
                           paste0('"', utils::head(bad, 3), '"', collapse = ", ")))
  })
  storage.mode(rgb) <- "double"
  dimnames(rgb) <- NULL
  rgb / 255
}

check_alpha <- function(x, name = "alpha") {
  if (length(x) > 0L && all(is.na(x)) && is.logical(x)) stop_arg(name, "must be in [0, 1], without NA")
  if (!is.numeric(x) || length(x) == 0L) stop_arg(name, "must be numbers in [0, 1]")
  if (anyNA(x) || any(x < 0 | x > 1)) stop_arg(name, "must be in [0, 1], without NA")
  as.double(x)
}

check_face_style <- function(x, name) {
  long <- c("filled", "lines", "points", "culled")
  short <- c("fill", "line", "point", "cull")
  if (!is.character(x) || length(x) != 1L || is.na(x) || !nzchar(x)) {
    stop_arg(name, 'must be one of "fill", "line", "point" or "cull"')
  }
  hit <- pmatch(x, long)
  if (is.na(hit)) {
    stop_arg(name, sprintf('must be one of "fill", "line", "point" or "cull", not "%s"', x))
  }
  short[hit]
}

# x, y, z as xyz.coords() understands them (a matrix, list or data frame in
# x works), checked to be numeric, of one length that R can index. `names`
# are the arguments' names in messages (a, b, c for directions and normals);
# `recycle` recycles the three to the longest, as classic RGL's rgl.vertex().
check_xyz <- function(x, y, z, names = c("x", "y", "z"), recycle = FALSE) {
  if (missing(x) || is.null(x)) stop_arg(names[1], "must hold coordinates, not NULL")
  # Before anything is copied or allocated: VTK's 32-bit counts and R's
  # integer ids cannot address more vertices.
  if (max(length(x), length(y), length(z)) > .Machine$integer.max) {
    stop("more than 2^31 - 1 vertices are not supported", call. = FALSE)
  }
  for (arg in list(list(x, names[1]), list(y, names[2]), list(z, names[3]))) {
    v <- arg[[1]]
    if (is.null(v) || is.list(v) || is.matrix(v)) next
    if (!is.numeric(v) && !(is.logical(v) && all(is.na(v)))) {
      stop_arg(arg[[2]], sprintf("must be numeric, not %s", class(v)[1]))
    }
  }
  xyz <- tryCatch(grDevices::xyz.coords(x, y, z, recycle = recycle), error = function(e) {
    msg <- conditionMessage(e)
    for (k in 1:3) msg <- gsub(sprintf("'%s'", c("x", "y", "z")[k]), sprintf("'%s'", names[k]),
                               msg, fixed = TRUE)
    stop(msg, call. = FALSE)
  })
  if (recycle) xyz <- xyz_triples(xyz, y, z)
  for (k in 1:3) {
    v <- xyz[[c("x", "y", "z")[k]]]
    if (!is.numeric(v) && !all(is.na(v))) stop_arg(names[k], "must be numeric")
    xyz[[c("x", "y", "z")[k]]] <- as.double(v)
  }
  xyz[c("x", "y", "z")]
}

# A plain vector x alone, as rgl 1.0.1 reads it where it recycles (rgl.vertex()):
# consecutive x, y, z triples, so that spheres3d(c(0, 0, 0)) is one sphere.
xyz_triples <- function(xyz, y, z) {
  n <- length(xyz$x)
  if (is.null(y) && is.null(z) && !length(xyz$y) && !length(xyz$z) && n && n %% 3L == 0L) {
    v <- xyz$x
    xyz$x <- v[seq(1L, n, by = 3L)]
    xyz$y <- v[seq(2L, n, by = 3L)]
    xyz$z <- v[seq(3L, n, by = 3L)]
  }
  xyz
}

# The longest label drawn, in characters (?rgl.texts): every distinct label is
# rendered to an image, and one of 1e7 characters took minutes and gigabytes.
max_label_chars <- 10000L

check_label_length <- function(text, name) {
  n <- nchar(text, type = "chars", allowNA = TRUE)
  long <- which(!is.na(n) & n > max_label_chars)
  if (length(long)) {
    stop_arg(name, sprintf("has a label of %d characters (label %d); at most %d are allowed",
                           n[long[1]], long[1], max_label_chars))
  }
  invisible(text)
}

# A texture file, checked when the material is set rather than when a shape
# first uses it: it must name an existing regular file after symbolic links
# are followed. A FIFO would block the PNG reader until a writer came (for
# ever if none did); a directory or device is no image. Returns the
# normalised path.
check_texture <- function(texture, name = "texture") {
  texture <- check_string(texture, name)
  path <- path.expand(texture)
  kind <- rglvtk_file_kind(path)
  if (kind == "missing") stop_arg(name, sprintf("names no file: \"%s\"", texture))
  if (kind != "regular") {
    stop_arg(name, sprintf("must name a regular file (a PNG), but \"%s\" is a %s", texture, kind))
  }
  normalizePath(path)
}

# Labels as every text entry point takes them: atomic values as
# character, in UTF-8; invalid UTF-8 (which VTK's text renderer turns into an
# empty texture, warning on every later render) and over-long labels are
# errors naming the caller's own argument (`text`, `main`, `xlab`, ...).
# NA stays NA (no label).
check_labels <- function(text, name) {
  if (!is.atomic(text)) stop_arg(name, "must be a character vector")
  text <- enc2utf8(as.character(text))
  bad <- which(!is.na(text) & !validUTF8(text))
  if (length(bad)) {
    stop_arg(name, sprintf("holds invalid UTF-8 (label %s)",
                           paste(utils::head(bad, 3), collapse = ", ")))
  }
  check_label_length(text, name)
  text
}

# Titles and axis labels (a named list: main, sub, xlab, ...), each checked
# under its own name; NULL ones are not drawn.
check_title_labels <- function(labels) {
  for (name in stats::na.omit(names(labels))) {
    if (!is.null(labels[[name]])) check_labels(labels[[name]], name)
  }
  invisible(labels)
}

# Text adjustment as graphics::text() takes it: one value (horizontal) or
# two; the vertical one defaults to the centre.
check_adj <- function(adj) {
  if (!is.numeric(adj) || !length(adj) %in% 1:2 || anyNA(adj) || any(!is.finite(adj))) {
    stop_arg("adj", "must be one or two finite numbers")
  }
  as.double(if (length(adj) == 1L) c(adj, 0.5) else adj)
}

clamp_with_warning <- function(x, name, min, max) {
  if (x < min || x > max) {
    clamped <- min(max(x, min), max)
    warning(sprintf("'%s' = %s is outside [%s, %s]; using %s", name, format(x), format(min),
                    format(max), format(clamped)), call. = FALSE)
    return(clamped)
  }
  x
}

# Radii of spheres and sprites: numbers >= 0; NA and Inf drop their item.
check_radius <- function(radius, name = "radius") {
  if (!(is.numeric(radius) || (is.logical(radius) && all(is.na(radius)))) ||
      length(radius) == 0L) {
    stop_arg(name, "must be numbers >= 0")
  }
  if (any(radius < 0, na.rm = TRUE)) stop_arg(name, "must be >= 0")
  as.double(radius)
}

# A block of the window: x, y (bottom-left corner) and width, height in
# pixels, whole numbers, inside the window of `size` (width, height).
check_viewport <- function(x, name, size) {
  if (!is.numeric(x) || length(x) != 4L || anyNA(x) || any(!is.finite(x)) ||
      any(x != round(x))) {
    stop_arg(name, "must be 4 whole numbers: x, y, width, height")
  }
  if (any(x[1:2] < 0) || any(x[3:4] < 0)) {
    stop_arg(name, "must have x, y, width and height >= 0")
  }
  if (x[1] + x[3] > size[1] || x[2] + x[4] > size[2]) {
    stop_arg(name, sprintf("c(%s) reaches outside the %d x %d window",
                           paste(format(x, trim = TRUE), collapse = ", "), size[1], size[2]))
  }
  as.integer(x)
}

# What rgl.projection() returns: 4 x 4 matrices model and proj, and the
# viewport view (x, y, width, height) with a positive size.
check_projection <- function(x, name = "projection") {
  ok_matrix <- function(m) is.numeric(m) && is.matrix(m) && all(dim(m) == 4L) && all(is.finite(m))
  if (!is.list(x) || !ok_matrix(x$model) || !ok_matrix(x$proj)) {
    stop_arg(name, "must be a list with 4 x 4 finite matrices 'model' and 'proj', as from rgl.projection()")
  }
  if (!is.numeric(x$view) || length(x$view) != 4L || any(!is.finite(x$view)) ||
      any(x$view[3:4] <= 0)) {
    stop_arg(name, "must have a viewport 'view' = c(x, y, width, height) with width, height > 0")
  }
  x
}

# Normals a, b, c (as xyz.coords() takes them) and offsets d of planes.
check_plane_args <- function(a, b, c, d) {
  normal <- check_xyz(a, b, c, names = c("a", "b", "c"), recycle = TRUE)
  if (length(normal$x) == 0L) stop_arg("a", "must hold at least one normal")
  if (!(is.numeric(d) || (is.logical(d) && all(is.na(d)))) || is.matrix(d) ||
      length(d) == 0L) {
    stop_arg("d", "must be a numeric vector of at least one offset")
  }
  normal$d <- as.double(d)
  normal
}

# Refuses, before it is built, a mesh the memory cannot hold: `vertices` at
# `bytes` each (the peak of R's copies while it is built, measured), e.g.
# "1e10 vertices of cylinder3d() ('center' x 'sides') need about 2200 GB of
# memory, but only 12 GB are available".
check_mesh_memory <- function(vertices, bytes, what) {
  rglvtk_require_memory(as.double(vertices) * bytes, as.double(vertices), what)
  invisible(vertices)
}

# A point light's position (?light3d): NULL when x, y and z are all NULL (a
# directional light), else the one point they give, from x alone when it
# holds all three coordinates (a matrix, list or data frame, as
# xyz.coords() takes it) or from three numbers.
check_light_position <- function(x, y, z) {
  if (is.null(x) && is.null(y) && is.null(z)) return(NULL)
  need <- "is missing: a point light needs x, y and z (or all three in x)"
  if (is.null(x)) stop_arg("x", need)
  if (!(is.null(y) && is.null(z) && (is.matrix(x) || is.list(x)))) {
    if (is.null(y)) stop_arg("y", need)
    if (is.null(z)) stop_arg("z", need)
  }
  xyz <- check_xyz(x, y, z)
  for (k in c("x", "y", "z")) {
    v <- xyz[[k]]
    if (length(v) == 0L) stop_arg(k, need)
    if (length(v) != 1L) stop_arg(k, "must give one position: a light is in one place at a time")
    if (!is.finite(v)) stop_arg(k, "must be a finite number")
  }
  c(xyz$x, xyz$y, xyz$z)
}
