test_that("with DISPLAY unset a subprocess still writes a correct PNG", {
  f <- tempfile(fileext = ".png")
  res <- run_r(c(
    "rgl.open(80, 50)",
    sprintf("rgl.snapshot('%s')", f),
    "info <- rglvtk:::rglvtk_display_info()",
    "cat('private', info$private, 'pid', info$pid, '\\n')"
  ), env = "DISPLAY=")
  expect_identical(res$status, 0L, info = res$output)
  expect_match(res$output, "private TRUE")
  img <- png::readPNG(f) * 255
  expect_identical(dim(img), c(50L, 80L, 3L))
  expect_all_pixels(img, c(0, 0, 0), tol = 0)
  # The private Xvfb does not outlive the R process that started it.
  pid <- as.integer(sub(".*pid (\\d+).*", "\\1", res$output))
  expect_true(wait_until(function() !process_exists(pid), 10))
})

test_that("DISPLAY naming a display that does not exist falls back to a private Xvfb", {
  f <- tempfile(fileext = ".png")
  res <- run_r(c(
    "rgl.open(30, 20)",
    sprintf("rgl.snapshot('%s')", f),
    "cat('private', rglvtk:::rglvtk_display_info()$private, '\\n')"
  ), env = "DISPLAY=:9753")
  expect_identical(res$status, 0L, info = res$output)
  expect_match(res$output, "cannot connect to the X display ':9753'")
  expect_match(res$output, "private TRUE")
  expect_identical(dim(png::readPNG(f)), c(20L, 30L, 3L))
})

test_that("an unreachable TCP display is refused quickly, not waited on for minutes", {
  t0 <- Sys.time()
  res <- run_r(c(
    "rgl.open(30, 20)",
    "cat('private', rglvtk:::rglvtk_display_info()$private, '\\n')"
  ), env = "DISPLAY=127.0.0.1:5999")  # nothing listens on port 11999
  expect_identical(res$status, 0L, info = res$output)
  expect_match(res$output, "does not answer on port 11999")
  expect_match(res$output, "private TRUE")
  expect_lt(as.numeric(difftime(Sys.time(), t0, units = "secs")), 60)
})

test_that("on-screen windows without any display are a clear error, R survives", {
  res <- run_r(c(
    "r <- tryCatch(rgl.open(30, 20, offscreen = FALSE), error = conditionMessage)",
    "cat('result:', r, '\\n')",
    "cat('cur', rgl.cur(), '\\n')"
  ), env = "DISPLAY=")
  expect_identical(res$status, 0L, info = res$output)
  expect_match(res$output, "no X display for an on-screen window \\(offscreen = FALSE\\): DISPLAY is not set")
  expect_match(res$output, "cur 0")
})

test_that("without Xvfb and without a display the error says how to install it", {
  # No Xvfb on the PATH (Rscript itself is started by its full path).
  res <- run_r(c(
    "r <- tryCatch(rgl.open(30, 20), error = conditionMessage)",
    "cat('result:', r, '\\n')",
    "cat('cur', rgl.cur(), '\\n')"
  ), env = c("DISPLAY=", "PATH=/nonexistent"))
  expect_identical(res$status, 0L, info = res$output)
  expect_match(res$output, "Xvfb is not installed")
  expect_match(res$output, "apt-get install xvfb")
  expect_match(res$output, "cur 0")
})

test_that("an rglvtk.xvfb option that names no program is an error naming the option", {
  res <- run_r(c(
    "options(rglvtk.xvfb = '/nonexistent/Xvfb')",
    "r <- tryCatch(rgl.open(30, 20), error = conditionMessage)",
    "cat('result:', r, '\\n')",
    "cat('cur', rgl.cur(), '\\n')"
  ), env = "DISPLAY=")
  expect_identical(res$status, 0L, info = res$output)
  expect_match(res$output, "options\\(rglvtk.xvfb = \"/nonexistent/Xvfb\"\\) names no program")
  expect_match(res$output, "cur 0")
})

test_that("an Xvfb that fails to start is an error, not a dead R", {
  res <- run_r(c(
    "options(rglvtk.xvfb = '/bin/false')",
    "r <- tryCatch(rgl.open(30, 20), error = conditionMessage)",
    "cat('result:', r, '\\n')"
  ), env = "DISPLAY=")
  expect_identical(res$status, 0L, info = res$output)
  expect_match(res$output, paste0("result: Xvfb \\(/bin/false\\) exited with status 1; ",
                                 ".*\\(the Xvfb named by options\\(rglvtk.xvfb\\)\\)"))
  res <- run_r(c(
    "f <- tempfile(); writeLines('not a program', f); Sys.chmod(f, '0644')",
    "options(rglvtk.xvfb = f)",  # exists, but cannot be executed
    "r <- tryCatch(rgl.open(30, 20), error = conditionMessage)",
    "cat('result:', r, '\\n')"
  ), env = "DISPLAY=")
  expect_identical(res$status, 0L, info = res$output)
  expect_match(res$output, "result: Xvfb \\(.*\\) could not be executed")
})

test_that("a lost X server makes devices report an error and a new device recovers", {
  res <- run_r(c(
    "rgl.open(30, 20)",
    "tools::pskill(rglvtk:::rglvtk_display_info()$pid)",
    "Sys.sleep(0.5)",
    "f <- tempfile(fileext = '.png')",
    "r <- tryCatch(rgl.snapshot(f), error = conditionMessage)",
    "cat('result:', r, '\\n')",
    "rgl.close()",
    "rgl.open(40, 30); rgl.snapshot(f)",
    "cat('dim', dim(png::readPNG(f)), '\\n')"
  ), env = "DISPLAY=")
  expect_identical(res$status, 0L, info = res$output)
  expect_match(res$output, "result: device 1 lost its X display")
  expect_match(res$output, "dim 30 40 3")
})

test_that("an on-screen window on a real display renders there", {
  user <- local_user_display()
  f <- tempfile(fileext = ".png")
  res <- run_r(c(
    "rgl.open(64, 48)",
    sprintf("rgl.snapshot('%s')", f),
    "cat('private', rglvtk:::rglvtk_display_info()$private,",
    "    'offscreen', rglvtk:::rglvtk_device_info()$offscreen, '\\n')"
  ), env = paste0("DISPLAY=", user$display))
  expect_identical(res$status, 0L, info = res$output)
  expect_match(res$output, "private FALSE offscreen FALSE")
  img <- png::readPNG(f) * 255
  expect_identical(dim(img), c(48L, 64L, 3L))
  expect_all_pixels(img, c(0, 0, 0), tol = 0)
})

test_that("the display probe keeps its connection until R has its own, and is gone after", {
  # An X server ends (-terminate; without it, resets) when its last client
  # leaves: a probe that hung up before R connected made R's connection wait
  # for the reset (80 ms of every rgl.open() under xvfb-run), and here it
  # would lose the server altogether.
  user <- local_user_display(args = "-terminate")
  f <- tempfile(fileext = ".png")
  res <- run_r(c(
    "rgl.open(40, 30, offscreen = TRUE)",
    sprintf("rgl.snapshot('%s')", f),
    "info <- rglvtk:::rglvtk_display_info()",
    "me <- Sys.getpid()",
    "kids <- readLines(sprintf('/proc/%d/task/%d/children', me, me), warn = FALSE)",
    "kids <- scan(text = paste(kids, collapse = ' '), quiet = TRUE)",
    "cat('private', info$private, 'name', info$name, 'children', length(kids), '\\n')"
  ), env = paste0("DISPLAY=", user$display))
  expect_identical(res$status, 0L, info = res$output)
  expect_match(res$output, sprintf("private FALSE name %s children 0", user$display),
               info = res$output)
  expect_identical(dim(png::readPNG(f)), c(30L, 40L, 3L))
})

test_that("a display without GLX is detected before VTK could abort on it", {
  user <- local_user_display(args = "-extension GLX")
  f <- tempfile(fileext = ".png")
  res <- run_r(c(
    "rgl.open(30, 20)",
    sprintf("rgl.snapshot('%s')", f),
    "cat('private', rglvtk:::rglvtk_display_info()$private, '\\n')"
  ), env = paste0("DISPLAY=", user$display))
  expect_identical(res$status, 0L, info = res$output)
  expect_match(res$output, "has no GLX extension")
  expect_match(res$output, "private TRUE")
  expect_identical(dim(png::readPNG(f)), c(20L, 30L, 3L))
})

test_that("a display that accepts connections but never answers is given up on in time", {
  user <- local_stopped_display()
  f <- tempfile(fileext = ".png")
  t0 <- Sys.time()
  res <- run_r(c(
    "options(rglvtk.display.timeout = 2)",
    "t0 <- Sys.time()",
    "withCallingHandlers(rgl.open(30, 20), warning = function(w) {",
    "  cat('warning:', conditionMessage(w), '\\n'); invokeRestart('muffleWarning')",
    "})",
    "cat('open took', as.numeric(Sys.time() - t0, units = 'secs'), '\\n')",
    sprintf("rgl.snapshot('%s')", f),
    "cat('private', rglvtk:::rglvtk_display_info()$private, '\\n')"
  ), env = paste0("DISPLAY=", user$display), timeout = 60)
  expect_identical(res$status, 0L, info = res$output)
  expect_match(res$output, sprintf(paste0(
    "warning: rglvtk: DISPLAY=%s cannot be used: the X display '%s' accepted the connection ",
    "but did not answer within 2 s \\(options\\(rglvtk.display.timeout\\) sets the time\\)"),
    user$display, user$display))
  expect_match(res$output, "private TRUE")
  took <- as.numeric(sub(".*open took ([0-9.]+).*", "\\1", res$output))
  expect_gt(took, 1.9)
  expect_lt(took, 8)
  expect_identical(dim(png::readPNG(f)), c(20L, 30L, 3L))
})

test_that("a display named by options(rglvtk.display) is used; one that does not answer is an error", {
  stopped <- local_stopped_display()
  working <- local_user_display()
  res <- run_r(c(
    sprintf("options(rglvtk.display = '%s', rglvtk.display.timeout = 1)", stopped$display),
    "r <- tryCatch(rgl.open(30, 20), error = conditionMessage)",
    "cat('result:', r, '\\n')",
    "cat('cur', rgl.cur(), 'connected', rglvtk:::rglvtk_display_info()$connected, '\\n')",
    sprintf("options(rglvtk.display = '%s')", working$display),
    "rgl.open(30, 20)",
    "info <- rglvtk:::rglvtk_display_info()",
    "cat('name', info$name, 'private', info$private, '\\n')"
  ), env = "DISPLAY=", timeout = 60)
  expect_identical(res$status, 0L, info = res$output)
  expect_match(res$output, sprintf(paste0(
    "result: options\\(rglvtk.display = \"%s\"\\) names a display that cannot be used: ",
    ".*did not answer within 1 s"), stopped$display))
  expect_match(res$output, "cur 0 connected FALSE")
  expect_match(res$output, sprintf("name %s private FALSE", working$display))
})

test_that("a TCP display whose server never answers falls back to a private Xvfb", {
  # A listening socket that never accepts: the kernel completes the handshake.
  for (n in sample(300:900, 10)) {
    server <- tryCatch(serverSocket(6000 + n), error = function(e) NULL)
    if (!is.null(server)) break
  }
  skip_if(is.null(server), "no free TCP port for the test")
  withr::defer(close(server))
  res <- run_r(c(
    "options(rglvtk.display.timeout = 1)",
    "t0 <- Sys.time()",
    "rgl.open(30, 20)",
    "cat('open took', as.numeric(Sys.time() - t0, units = 'secs'), '\\n')",
    "cat('private', rglvtk:::rglvtk_display_info()$private, '\\n')"
  ), env = sprintf("DISPLAY=127.0.0.1:%d", n), timeout = 60)
  expect_identical(res$status, 0L, info = res$output)
  expect_match(res$output, "did not answer within 1 s")
  expect_match(res$output, "private TRUE")
  expect_lt(as.numeric(sub(".*open took ([0-9.]+).*", "\\1", res$output)), 6)
})

test_that("bad display options are errors that name the option", {
  res <- run_r(c(
    "for (o in list(list(rglvtk.display = 42), list(rglvtk.display = c('a', 'b')),",
    "               list(rglvtk.display.timeout = 0), list(rglvtk.display.timeout = 'x'),",
    "               list(rglvtk.display.timeout = NA))) {",
    "  old <- options(o)",
    "  cat('result:', tryCatch(rgl.open(30, 20), error = conditionMessage), '\\n')",
    "  options(old)",
    "}",
    "cat('cur', rgl.cur(), '\\n')"
  ), env = "DISPLAY=", timeout = 60)
  expect_identical(res$status, 0L, info = res$output)
  expect_match(res$output, "result: options\\(rglvtk.display = 42\\) must be \"private\" or the name")
  expect_match(res$output, "result: options\\(rglvtk.display = c\\(\"a\", \"b\"\\)\\) must be")
  expect_match(res$output, "result: 'rglvtk.display.timeout' must be between 0.01 and 3600, not 0")
  expect_match(res$output, "result: 'rglvtk.display.timeout' must be a single finite number")
  expect_match(res$output, "cur 0")
})

test_that("only the user who started the private Xvfb can connect to it", {
  skip_if_not(nzchar(Sys.which("xdpyinfo")), "xdpyinfo is not installed")
  as_nobody <- if (identical(Sys.info()[["effective_user"]], "root") && nzchar(Sys.which("setpriv"))) {
    "setpriv --reuid=nobody --regid=nogroup --clear-groups"
  }
  res <- run_r(c(
    "options(rglvtk.display = 'private')",
    "rgl.open(30, 20, offscreen = TRUE); shade3d(cube3d(), color = 'red')",
    "f <- tempfile(fileext = '.png'); rgl.snapshot(f)",
    "img <- png::readPNG(f); cat('red', any(img[, , 1] > img[, , 2] + 0.2), '\\n')",
    "info <- rglvtk:::rglvtk_display_info()",
    "cat('authority', info$authority, '\\n')",
    "cat('modes', system(sprintf('stat -c %%a %s %s', dirname(info$authority), info$authority), intern = TRUE), '\\n')",
    "try_connect <- function(cmd) cat(suppressWarnings(system(paste(cmd, '>/dev/null 2>&1'))), '')",
    "cat('no cookie:'); try_connect(sprintf('XAUTHORITY=/dev/null xdpyinfo -display %s', info$name)); cat('\\n')",
    sprintf("as_nobody <- '%s'", if (is.null(as_nobody)) "" else as_nobody),
    "if (nzchar(as_nobody)) { cat('nobody:'); try_connect(sprintf('%s env XAUTHORITY=%s xdpyinfo -display %s', as_nobody, info$authority, info$name)); cat('\\n') }",
    "cat('cookie:'); try_connect(sprintf('XAUTHORITY=%s xdpyinfo -display %s', info$authority, info$name)); cat('\\n')"
  ))
  expect_identical(res$status, 0L, info = res$output)
  expect_match(res$output, "red TRUE", info = res$output)
  expect_match(res$output, "modes 700 600", info = res$output)
  # xdpyinfo exits 1 when the server refuses it.
  expect_match(res$output, "no cookie:1 ", info = res$output)
  if (!is.null(as_nobody)) expect_match(res$output, "nobody:1 ", info = res$output)
  expect_match(res$output, "\ncookie:0 ", info = res$output)
  # The private directory goes with the server.
  authority <- sub(".*authority (\\S+).*", "\\1", res$output)
  expect_false(dir.exists(dirname(authority)))
})
