// rglvtk's web viewer: draws the scene that writeGLTF() writes (a .glb,
// base64) with three.js. It reads only the parts of glTF that rglvtk writes
// (one primitive per mesh, tightly packed accessors) plus rglvtk's extras:
// labels, background, bbox. Left drag turns the scene about the centre of
// the view (as rgl's "trackball"), the wheel or a right drag zooms.
(function () {
  "use strict";

  function decodeBase64(s) {
    var bin = atob(s), out = new Uint8Array(bin.length);
    for (var i = 0; i < bin.length; i++) out[i] = bin.charCodeAt(i);
    return out.buffer;
  }

  // The JSON and the binary chunk of a .glb.
  function parseGlb(buffer) {
    var dv = new DataView(buffer);
    if (dv.getUint32(0, true) !== 0x46546C67) throw new Error("not a glb");
    var jsonLength = dv.getUint32(12, true);
    var json = JSON.parse(new TextDecoder().decode(new Uint8Array(buffer, 20, jsonLength)));
    var binStart = 20 + jsonLength;
    var bin = binStart + 8 <= buffer.byteLength ?
      buffer.slice(binStart + 8, binStart + 8 + dv.getUint32(binStart, true)) : new ArrayBuffer(0);
    return { json: json, bin: bin };
  }

  var COMPONENTS = { SCALAR: 1, VEC2: 2, VEC3: 3, VEC4: 4 };

  function accessorArray(gltf, index) {
    var a = gltf.json.accessors[index], v = gltf.json.bufferViews[a.bufferView];
    var n = a.count * COMPONENTS[a.type], offset = v.byteOffset || 0;
    var slice = gltf.bin.slice(offset, offset + v.byteLength);
    if (a.componentType === 5126) return new Float32Array(slice, 0, n);
    if (a.componentType === 5125) return new Uint32Array(slice, 0, n);
    if (a.componentType === 5121) return new Uint8Array(slice, 0, n);
    throw new Error("unsupported accessor type " + a.componentType);
  }

  function color3(c) { return new THREE.Color(c[0], c[1], c[2]); }

  function loadTexture(gltf, index, onload) {
    var t = gltf.json.textures[index], img = gltf.json.images[t.source];
    var v = gltf.json.bufferViews[img.bufferView];
    var blob = new Blob([new Uint8Array(gltf.bin, v.byteOffset || 0, v.byteLength)],
                        { type: img.mimeType });
    var tex = new THREE.Texture();
    var image = new Image();
    tex.flipY = false;  // glTF's texture coordinates run down the image
    tex.wrapS = tex.wrapT = THREE.RepeatWrapping;
    var s = gltf.json.samplers[t.sampler] || {};
    tex.magFilter = s.magFilter === 9728 ? THREE.NearestFilter : THREE.LinearFilter;
    var minFilters = { 9728: THREE.NearestFilter, 9729: THREE.LinearFilter,
      9984: THREE.NearestMipmapNearestFilter, 9985: THREE.LinearMipmapNearestFilter,
      9986: THREE.NearestMipmapLinearFilter, 9987: THREE.LinearMipmapLinearFilter };
    tex.minFilter = minFilters[s.minFilter] || THREE.LinearFilter;
    tex.generateMipmaps = tex.minFilter !== THREE.NearestFilter && tex.minFilter !== THREE.LinearFilter;
    image.onload = function () { tex.image = image; tex.needsUpdate = true; onload(); };
    image.src = URL.createObjectURL(blob);
    return tex;
  }

  function makeObject(gltf, meshIndex, lights, requestRender) {
    var prim = gltf.json.meshes[meshIndex].primitives[0];
    var matJson = gltf.json.materials[prim.material];
    var ex = matJson.extras || {};
    var geo = new THREE.BufferGeometry();
    var at = prim.attributes;
    geo.setAttribute("position", new THREE.BufferAttribute(accessorArray(gltf, at.POSITION), 3));
    if (at.NORMAL !== undefined) geo.setAttribute("normal", new THREE.BufferAttribute(accessorArray(gltf, at.NORMAL), 3));
    geo.setAttribute("color", new THREE.BufferAttribute(accessorArray(gltf, at.COLOR_0), 4, true));
    if (at.TEXCOORD_0 !== undefined) geo.setAttribute("uv", new THREE.BufferAttribute(accessorArray(gltf, at.TEXCOORD_0), 2));
    geo.setIndex(new THREE.BufferAttribute(accessorArray(gltf, prim.indices), 1));
    var transparent = matJson.alphaMode === "BLEND";
    var common = { vertexColors: true, transparent: transparent, depthWrite: !transparent };
    var unlit = matJson.extensions && matJson.extensions.KHR_materials_unlit;
    if (prim.mode === 0) {
      return new THREE.Points(geo, new THREE.PointsMaterial(Object.assign(
        { size: ex.size || 1, sizeAttenuation: false }, common)));
    }
    if (prim.mode === 1) {
      return new THREE.LineSegments(geo, new THREE.LineBasicMaterial(Object.assign(
        { linewidth: ex.size || 1 }, common)));
    }
    var side = matJson.doubleSided ? THREE.DoubleSide : THREE.FrontSide;
    if (ex.front === "cull" && ex.back !== "cull") side = THREE.BackSide;
    var params = Object.assign({ side: side, wireframe: ex.front === "line" }, common);
    var pbr = matJson.pbrMetallicRoughness || {};
    if (pbr.baseColorTexture) params.map = loadTexture(gltf, pbr.baseColorTexture.index, requestRender);
    var material;
    if (unlit) {
      material = new THREE.MeshBasicMaterial(params);
    } else {
      // OpenGL's fixed pipeline as rgl lights it: ambient (light x material)
      // and emission add a constant colour, specular uses the light's.
      var emissive = matJson.emissiveFactor ? color3(matJson.emissiveFactor) : new THREE.Color(0, 0, 0);
      var spec = new THREE.Color(0, 0, 0);
      lights.forEach(function (l) {
        var e = l.extras || {};
        if (ex.ambient && e.ambient) emissive.add(color3(e.ambient).multiply(color3(ex.ambient)));
        if (ex.specular && e.specular) spec.add(color3(e.specular).multiply(color3(ex.specular)));
      });
      params.emissive = emissive;
      // three.js's Blinn-Phong scales the highlight by (shininess / 2 + 1) / 4
      // (a normalised lobe); OpenGL's is pow(n.h, shininess) alone.
      params.specular = spec.multiplyScalar(4 / ((ex.shininess === undefined ? 50 : ex.shininess) / 2 + 1));
      params.shininess = ex.shininess === undefined ? 50 : ex.shininess;
      params.flatShading = ex.smooth === false;
      material = new THREE.MeshPhongMaterial(params);
    }
    return new THREE.Mesh(geo, material);
  }

  function matrixOf(node) {
    var m = new THREE.Matrix4();
    if (node.matrix) m.fromArray(node.matrix);
    return m;
  }

  function cssColor(c) {
    return "rgba(" + Math.round(255 * c[0]) + "," + Math.round(255 * c[1]) + "," +
      Math.round(255 * c[2]) + "," + (c.length > 3 ? c[3] : 1) + ")";
  }

  // The scene of a glb in `el`; returns the viewer's state.
  function build(el, x) {
    var gltf = parseGlb(decodeBase64(x.glb));
    var json = gltf.json, extras = json.scenes[0].extras || {};
    var state = { el: el, gltf: gltf, labels: [], renders: 0, beforeRender: [] };
    THREE.ColorManagement.enabled = false;  // colours as rgl gives them, unconverted
    var renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true, alpha: false });
    renderer.outputColorSpace = THREE.LinearSRGBColorSpace;
    renderer.useLegacyLights = true;  // OpenGL's light intensities, as the device's
    renderer.setPixelRatio(window.devicePixelRatio || 1);
    var bg = extras.background || [1, 1, 1, 1];
    renderer.setClearColor(color3(bg), 1);
    el.style.position = "relative";
    el.style.overflow = "hidden";
    el.innerHTML = "";
    el.appendChild(renderer.domElement);
    renderer.domElement.style.display = "block";

    var scene = new THREE.Scene();
    var nodes = json.nodes;
    var dataIndex = -1, cameraIndex = -1;
    json.scenes[0].nodes.forEach(function (i) {
      if (nodes[i].name === "data") dataIndex = i;
      if (nodes[i].camera !== undefined) cameraIndex = i;
    });
    var lightDefs = (json.extensions && json.extensions.KHR_lights_punctual &&
                     json.extensions.KHR_lights_punctual.lights) || [];
    function render() { state.render(); }

    // The data, turned by the mouse about the view's centre.
    var pivot = new THREE.Group(), data = new THREE.Group();
    data.matrixAutoUpdate = false;
    data.matrix.copy(matrixOf(nodes[dataIndex]));
    pivot.add(data);
    scene.add(pivot);

    function lightNode(node) {
      var def = lightDefs[node.extensions.KHR_lights_punctual.light];
      var light = new THREE.DirectionalLight(color3(def.color), def.intensity || 1);
      // A glTF light shines along its node's -Z: put the light on +Z.
      var m = matrixOf(node), dir = new THREE.Vector3(m.elements[8], m.elements[9], m.elements[10]);
      light.position.copy(dir);
      return light;
    }

    // Labels face the screen at a fixed pixel size and are hidden behind
    // nearer shapes, as the device draws them: sprites of a canvas, placed
    // and scaled before each render.
    function addLabel(text, at, color, fontSize, adj) {
      var ratio = window.devicePixelRatio || 1, canvas = document.createElement("canvas");
      var ctx = canvas.getContext("2d"), font = fontSize * ratio + "px sans-serif";
      ctx.font = font;
      var w = Math.max(1, Math.ceil(ctx.measureText(text).width)), h = Math.ceil(fontSize * 1.25 * ratio);
      canvas.width = w; canvas.height = h;
      ctx.font = font;
      ctx.textBaseline = "middle";
      ctx.fillStyle = cssColor(color);
      ctx.fillText(text, 0, h / 2);
      var tex = new THREE.CanvasTexture(canvas);
      tex.minFilter = THREE.LinearFilter;
      var sprite = new THREE.Sprite(new THREE.SpriteMaterial({ map: tex, transparent: true,
        depthWrite: false, sizeAttenuation: false }));
      sprite.center.set(adj[0], adj[1]);
      sprite.name = "label";
      scene.add(sprite);
      var label = { sprite: sprite, at: at, width: w / ratio, height: h / ratio };
      state.labels.push(label);
      return label;
    }

    (nodes[dataIndex].children || []).forEach(function (i) {
      var node = nodes[i];
      if (node.mesh !== undefined) {
        var obj = makeObject(gltf, node.mesh, lightDefs, render);
        obj.name = node.name;
        data.add(obj);
        var ne = node.extras || {};
        if (ne.labels) {
          var pos = obj.geometry.getAttribute("position"), col = obj.geometry.getAttribute("color");
          obj.visible = false;  // texts draw their labels, not their anchors
          ne.labels.forEach(function (text, k) {
            addLabel(text, new THREE.Vector3(pos.getX(k), pos.getY(k), pos.getZ(k)),
                     [col.getX(k), col.getY(k), col.getZ(k), 1], 16, ne.adj || [0.5, 0.5]);
          });
        }
      } else if (node.extensions && node.extensions.KHR_lights_punctual) {
        var l = lightNode(node);
        data.add(l);
        data.add(l.target);
      }
    });

    // The bbox: the box's far faces from inside (as rgl draws it) and tick
    // labels along one edge of each axis.
    if (extras.bbox) {
      var b = extras.bbox, lo = b.box.lo, hi = b.box.hi;
      var size = [hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]];
      var boxGeo = new THREE.BoxGeometry(Math.max(size[0], 1e-9), Math.max(size[1], 1e-9), Math.max(size[2], 1e-9));
      // Lit like any shape, as the device draws it (its inside: BackSide).
      var boxParams = { color: color3(b.color), side: THREE.BackSide,
        transparent: b.color[3] < 1, opacity: b.color[3], depthWrite: b.color[3] >= 1 };
      var boxMaterial;
      if (b.lit) {
        var n = b.shininess === undefined ? 50 : b.shininess, spec = new THREE.Color(0, 0, 0);
        lightDefs.forEach(function (l) {
          if (l.extras && l.extras.specular && b.specular) spec.add(color3(l.extras.specular).multiply(color3(b.specular)));
        });
        boxParams.specular = spec.multiplyScalar(4 / (n / 2 + 1));
        boxParams.shininess = n;
        if (b.emission) boxParams.emissive = color3(b.emission);
        boxMaterial = new THREE.MeshPhongMaterial(boxParams);
      } else {
        boxMaterial = new THREE.MeshBasicMaterial(boxParams);
      }
      var box = new THREE.Mesh(boxGeo, boxMaterial);
      box.position.set((lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, (lo[2] + hi[2]) / 2);
      box.name = "bbox";
      data.add(box);
      // Ticks and labels go on one contour edge per axis, the one nearest
      // the eye, chosen again when the view turns (as the device does,
      // model/BBox.cpp's chooseEdges).
      var tickGeo = new THREE.BufferGeometry();
      var ticks = new THREE.LineSegments(tickGeo, new THREE.LineBasicMaterial({ color: color3(b.tickColor) }));
      data.add(ticks);
      var axisLabels = b.axes.map(function (axis) {
        return axis.labels.map(function (text) {
          return addLabel(text, new THREE.Vector3(), b.tickColor, b.fontSize || 14, [0.5, 0.5]);
        });
      });
      var corner = function (k) {
        return [k & 1 ? hi[0] : lo[0], k & 2 ? hi[1] : lo[1], k & 4 ? hi[2] : lo[2]];
      };
      var face = function (a, side) {
        var bb = (a + 1) % 3, c = (a + 2) % 3, cycle = [[0, 0], [1, 0], [1, 1], [0, 1]];
        var f = cycle.map(function (q) { return (side << a) | (q[0] << bb) | (q[1] << c); });
        return side === 0 ? f.reverse() : f;
      };
      var lastKey = null;
      state.beforeRender.push(function () {
        var inv = new THREE.Matrix4().copy(data.matrixWorld).invert();
        var eye = camera.position.clone().applyMatrix4(inv);
        var towards = new THREE.Vector3(0, 0, 1).applyQuaternion(camera.quaternion)
          .transformDirection(inv);
        var ortho = camera.isOrthographicCamera, e3 = [eye.x, eye.y, eye.z], t3 = [towards.x, towards.y, towards.z];
        var adj = [], a, k;
        for (k = 0; k < 64; k++) adj.push(0);
        for (a = 0; a < 3; a++) {
          var seen = ortho ? [t3[a] >= 0, t3[a] < 0] : [e3[a] > lo[a], e3[a] < hi[a]];
          for (var sd = 0; sd < 2; sd++) {
            if (!seen[sd]) continue;
            var f = face(a, sd);
            for (k = 0; k < 4; k++) adj[8 * f[k] + f[(k + 1) % 4]] = 1;
          }
        }
        var edges = [null, null, null], best = [Infinity, Infinity, Infinity];
        for (var i = 0; i < 8; i++) for (var j = 0; j < 8; j++) {
          if (!adj[8 * i + j] || adj[8 * j + i]) continue;
          var x = i ^ j;
          a = x === 1 ? 0 : x === 2 ? 1 : x === 4 ? 2 : -1;
          if (a < 0) continue;
          var p = corner(i), q = corner(j), mid = [(p[0] + q[0]) / 2, (p[1] + q[1]) / 2, (p[2] + q[2]) / 2];
          var score = ortho ? -(mid[0] * t3[0] + mid[1] * t3[1] + mid[2] * t3[2]) :
            Math.pow(mid[0] - e3[0], 2) + Math.pow(mid[1] - e3[1], 2) + Math.pow(mid[2] - e3[2], 2);
          if (score < best[a]) { best[a] = score; edges[a] = i; }
        }
        var key = edges.join(",");
        if (key === lastKey) return;
        lastKey = key;
        var pts = [], d = Math.sqrt(0.5);
        for (a = 0; a < 3; a++) {
          var e0 = edges[a], bb = (a + 1) % 3, c = (a + 2) % 3;
          axisLabels[a].forEach(function (l) { l.sprite.visible = e0 !== null; });
          if (e0 === null) continue;
          var out = [0, 0, 0];
          out[bb] = (e0 >> bb) & 1 ? d : -d;
          out[c] = (e0 >> c) & 1 ? d : -d;
          var base = corner(e0);
          b.axes[a].at.forEach(function (v, n) {
            var p0 = base.slice();
            p0[a] = v;
            pts.push(p0[0], p0[1], p0[2], p0[0] + out[0] * b.tickLength, p0[1] + out[1] * b.tickLength,
                     p0[2] + out[2] * b.tickLength);
            axisLabels[a][n].at.set(p0[0] + 2.5 * out[0] * b.tickLength, p0[1] + 2.5 * out[1] * b.tickLength,
                                    p0[2] + 2.5 * out[2] * b.tickLength);
          });
        }
        tickGeo.setAttribute("position", new THREE.Float32BufferAttribute(pts, 3));
        tickGeo.computeBoundingSphere();
      });
    }

    // The camera as the device frames the window.
    var cnode = nodes[cameraIndex], cdef = json.cameras[cnode.camera], camera;
    if (cdef.type === "orthographic") {
      var o = cdef.orthographic;
      camera = new THREE.OrthographicCamera(-o.xmag, o.xmag, o.ymag, -o.ymag, o.znear, o.zfar);
    } else {
      var p = cdef.perspective;
      camera = new THREE.PerspectiveCamera(p.yfov * 180 / Math.PI, p.aspectRatio || 1, p.znear, p.zfar);
    }
    matrixOf(cnode).decompose(camera.position, camera.quaternion, camera.scale);
    (cnode.children || []).forEach(function (i) {
      var l = lightNode(nodes[i]);
      camera.add(l);
      camera.add(l.target);
    });
    scene.add(camera);
    var focal = new THREE.Vector3().fromArray((cnode.extras && cnode.extras.focalPoint) || [0, 0, 0]);
    // The pivot turns about the focal point: data are placed relative to it.
    pivot.position.copy(focal);
    data.matrix.premultiply(new THREE.Matrix4().makeTranslation(-focal.x, -focal.y, -focal.z));
    var aspect0 = extras.width / extras.height;

    state.renderer = renderer; state.scene = scene; state.camera = camera; state.pivot = pivot;
    state.data = data; state.focal = focal;
    state.resize = function (w, h) {
      w = Math.max(1, w); h = Math.max(1, h);
      renderer.setSize(w, h, true);
      var aspect = w / h;
      if (camera.isPerspectiveCamera) {
        // The device's angle spans the window's smaller side.
        var half = Math.atan(Math.tan(cdef.perspective.yfov / 2) *
                             Math.min(1, aspect0) / Math.min(1, aspect));
        camera.fov = 2 * half * 180 / Math.PI;
        camera.aspect = aspect;
      } else {
        var ymag = cdef.orthographic.ymag * Math.min(1, aspect0) / Math.min(1, aspect);
        camera.top = ymag; camera.bottom = -ymag;
        camera.left = -ymag * aspect; camera.right = ymag * aspect;
      }
      camera.updateProjectionMatrix();
      state.width = w; state.height = h;
      state.render();
    };
    state.render = function () {
      scene.updateMatrixWorld(true);
      camera.updateProjectionMatrix();
      state.beforeRender.forEach(function (f) { f(); });
      var e = camera.projectionMatrix.elements;
      state.labels.forEach(function (l) {
        l.sprite.position.copy(l.at).applyMatrix4(data.matrixWorld);
        // Without size attenuation a sprite of scale s spans P s of the
        // normalised screen (2 across): this gives its size in pixels.
        l.sprite.scale.set(2 * l.width / (e[0] * state.width), 2 * l.height / (e[5] * state.height), 1);
      });
      renderer.render(scene, camera);
      state.renders++;
    };
    attachMouse(state);
    return state;
  }

  // Left drag: a virtual trackball about the view's centre; wheel and right
  // drag: zoom (camera.zoom, which scales the frustum as rgl's zoom does).
  function attachMouse(state) {
    var canvas = state.renderer.domElement, last = null, button = 0;
    canvas.addEventListener("contextmenu", function (e) { e.preventDefault(); });
    function ball(x, y) {
      var r = canvas.getBoundingClientRect();
      var px = (2 * (x - r.left) - r.width) / r.width, py = (r.height - 2 * (y - r.top)) / r.height;
      var d = px * px + py * py;
      return new THREE.Vector3(px, py, d < 1 ? Math.sqrt(1 - d) : 0).normalize();
    }
    canvas.addEventListener("mousedown", function (e) {
      button = e.button;
      last = button === 0 ? ball(e.clientX, e.clientY) : e.clientY;
      e.preventDefault();
    });
    window.addEventListener("mouseup", function () { last = null; });
    window.addEventListener("mousemove", function (e) {
      if (last === null) return;
      if (button === 0) {
        var now = ball(e.clientX, e.clientY);
        var axis = new THREE.Vector3().crossVectors(last, now);
        var angle = Math.acos(Math.min(1, Math.max(-1, last.dot(now))));
        if (axis.lengthSq() > 1e-12 && angle > 0) {
          // The axis is in the camera's frame: turn it into the world's.
          axis.normalize().applyQuaternion(state.camera.quaternion);
          var q = new THREE.Quaternion().setFromAxisAngle(axis, angle);
          state.pivot.quaternion.premultiply(q);
          state.pivot.updateMatrixWorld(true);
        }
        last = now;
      } else {
        zoomBy(Math.exp((e.clientY - last) / 200));
        last = e.clientY;
      }
      state.render();
    });
    function zoomBy(f) {
      state.camera.zoom = Math.min(100, Math.max(0.01, state.camera.zoom / f));
      state.camera.updateProjectionMatrix();
    }
    canvas.addEventListener("wheel", function (e) {
      zoomBy(Math.exp(e.deltaY / 500));
      state.render();
      e.preventDefault();
    }, { passive: false });
  }

  HTMLWidgets.widget({
    name: "rglvtkWidget",
    type: "output",
    factory: function (el, width, height) {
      var state = null;
      return {
        renderValue: function (x) {
          state = build(el, x);
          el.rglvtk = state;  // for scripts and tests
          state.resize(el.clientWidth || width, el.clientHeight || height);
          el.setAttribute("data-rglvtk-ready", "true");
        },
        resize: function (w, h) { if (state) state.resize(w, h); }
      };
    }
  });
})();
