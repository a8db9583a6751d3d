# The web viewer: an htmlwidget that draws the current subscene with
# three.js (vendored in inst/htmlwidgets/lib/three, r160, MIT). The scene
# travels as the .glb that writeGLTF() writes, so the browser sees the
# triangles, colours and camera the device draws.

#' An interactive web viewer of the scene
#'
#' `rglvtkWidget()` returns an htmlwidget that shows the device's scene in
#' a web browser, the RStudio viewer, an R Markdown or Quarto HTML document or
#' a file saved by [htmlwidgets::saveWidget()] (also with
#' `selfcontained = TRUE`): the same viewpoint, colours, transparency,
#' lights, textures, bbox and texts, drawn with three.js, which is part of
#' the package, so the page works offline. The left mouse button turns the
#' scene (as rgl's "trackball"); the wheel and the right button zoom.
#' `rglwidget()` is the same under rgl's name.
#'
#' Every subscene of the window (as [mfrow3d()] and [layout3d()] make them)
#' is drawn in its own viewport with its own viewpoint, lights, background
#' and bbox; a subscene without a background of its own is drawn over its
#' parent's picture, as on the device. A drag or the wheel moves the
#' viewpoint of the subscene under the mouse (where its model and
#' projection come from, so subscenes that share a viewpoint move
#' together, as on the device). Fog (`bg3d(fog = )`: linear, exp, exp2) and
#' the background sphere (`bg3d(sphere = TRUE)`) are drawn as the device
#' draws them. Floating margin text ([mtext3d()], [title3d()]'s labels)
#' moves with the edges [bbox3d()] puts its ticks on as the view turns, as on
#' the device.
#'
#' Each subscene travels as the glTF of [writeGLTF()] (its own shapes, the
#' camera framed for its viewport), embedded in the page. three.js
#' was chosen over vtk.js by size and by what it needs: its single-file
#' build (`three.min.js`, r160) is 654 KB against 2.4 MB for vtk.js's
#' (`vtk.js`, 37.3), and the viewer needs meshes, lines, points, Phong
#' lighting, textures and blending, which both have.
#'
#' What differs from the device: lines are 1 pixel wide whatever `lwd`
#' (WebGL draws no wider lines; rgl's `rglwidget()` has the same limit);
#' texts are drawn by the browser in the device's font family (the DejaVu
#' font installed there, else its generic family) and size, so glyphs differ a
#' little; the browser anti-aliases edges; par3d's
#' `listeners` and mouse modes other than trackball and zoom are not
#' followed; sprites keep the orientation of the view they were exported
#' in.
#'
#' @param ids The shapes to show (from [ids3d()]); `NULL`: all of them.
#' @param width,height The widget's size in pixels (CSS); `NULL`: the
#'   device's window size, or the document's figure size in knitr.
#' @param elementId The HTML element id; `NULL`: generated.
#' @param x In `rglwidget()`: rgl's scene object; rglvtk shows the current
#'   device, so it must be missing.
#' @param ... In `rglwidget()`: rgl's other arguments, ignored.
#' @return An htmlwidget (class `rglvtkWidget`).
#' @seealso [writeGLTF()], [setupKnitr()]
#' @examples
#' open3d(windowRect = c(0, 0, 300, 300))
#' spheres3d(0, 0, 0, radius = 1, color = "tomato")
#' w <- rglvtkWidget()
#' f <- tempfile(fileext = ".html")
#' htmlwidgets::saveWidget(w, f, selfcontained = FALSE)
#' file.exists(f)
#' close3d()
#' @export
rglvtkWidget <- function(ids = NULL, width = NULL, height = NULL, elementId = NULL) {
  if (!requireNamespace("htmlwidgets", quietly = TRUE)) {
    stop("rglvtkWidget() needs the htmlwidgets package", call. = FALSE)
  }
  ids <- export_ids(ids, NULL)
  if (!is.null(width)) width <- check_count(width, "width", 1, 10000)
  if (!is.null(height)) height <- check_count(height, "height", 1, 10000)
  if (!is.null(elementId)) elementId <- check_string(elementId, "elementId")
  ensure_device3d()
  scene <- vtk_call(rglvtk_widget_subscenes, ids)
  subscenes <- lapply(scene$subscenes, function(s) {
    list(id = s$id, parent = s$parent, viewport = s$viewport, model = s$model,
         projection = s$projection, glb = s$glb)
  })
  htmlwidgets::createWidget(
    "rglvtkWidget",
    list(width = scene$width, height = scene$height, subscenes = subscenes),
    width = width, height = height, package = "rglvtk", elementId = elementId,
    sizingPolicy = htmlwidgets::sizingPolicy(
      defaultWidth = scene$width, defaultHeight = scene$height, padding = 0,
      browser.fill = FALSE, viewer.fill = TRUE, knitr.figure = TRUE)
  )
}

#' @rdname rglvtkWidget
#' @export
rglwidget <- function(x, width = NULL, height = NULL, elementId = NULL, ...) {
  if (!missing(x)) stop_arg("x", "is not supported: rglvtk shows the current device")
  rglvtkWidget(width = width, height = height, elementId = elementId)
}

#' @rdname rglvtkWidget
#' @param outputId,expr,env,quoted For Shiny: the output's id, an expression
#'   that makes an `rglvtkWidget()`, its environment and whether it is quoted.
#' @export
rglvtkWidgetOutput <- function(outputId, width = "100%", height = "400px") {
  htmlwidgets::shinyWidgetOutput(outputId, "rglvtkWidget", width, height, package = "rglvtk")
}

#' @rdname rglvtkWidget
#' @export
renderRglvtkWidget <- function(expr, env = parent.frame(), quoted = FALSE) {
  if (!quoted) expr <- substitute(expr)
  htmlwidgets::shinyRenderWidget(expr, rglvtkWidgetOutput, env, quoted = TRUE)
}
