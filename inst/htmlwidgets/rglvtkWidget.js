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

  // Measured against the device's pictures: its baseline sits this many
  // pixels higher than rgl's rule puts it (VTK's rounding of the anchor).
  var LABEL_RAISE = 0, INK_PAD_X = 0, INK_PAD_Y = 1;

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
    var obj = null;
    if (prim.mode === 0) {
      obj = new THREE.Points(geo, new THREE.PointsMaterial(Object.assign(
        { size: ex.size || 1, sizeAttenuation: false }, common)));
    } else if (prim.mode === 1) {
      obj = new THREE.LineSegments(geo, new THREE.LineBasicMaterial(Object.assign(
        { linewidth: ex.size || 1 }, common)));
    }
    if (obj) {
      obj.userData.fog = ex.fog !== false;
      return obj;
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
    var mesh = new THREE.Mesh(geo, material);
    mesh.userData.fog = ex.fog !== false;
    return mesh;
  }

  // The CSS font of the device's font at `px` pixels, from the family, style
  // and generic family the glTF carries (never the font file's path); the
  // generic family after it, as the browser's own sans-serif (often Arial's
  // metrics) is 10 % narrower than DejaVu Sans.
  function cssFont(font, px) {
    font = font || {};
    var family = String(font.family || "").replace(/["\\]/g, "");
    var generic = /^(serif|sans-serif|monospace)$/.test(font.generic) ? font.generic : "sans-serif";
    return (font.italic ? "italic " : "") + (font.bold ? "bold " : "") + px + "px " +
      (family ? "\"" + family + "\", " : "") + generic;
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

  // One subscene: the scene of its glb, drawn by `view` (the widget's
  // renderer) in its own viewport with its own camera.
  function buildSubscene(view, sub) {
    var gltf = parseGlb(decodeBase64(sub.glb));
    var json = gltf.json, extras = json.scenes[0].extras || {};
    var state = { id: sub.id, model: sub.model, projection: sub.projection,
                  viewport: sub.viewport, gltf: gltf, labels: [], beforeRender: [],
                  ownBackground: extras.ownBackground !== false,
                  background: color3(extras.background || [1, 1, 1, 1]) };
    var renderer = view.renderer;

    var scene = new THREE.Scene();
    var nodes = json.nodes;
    var dataIndex = -1, cameraIndex = -1;
    json.scenes[0].nodes.forEach(function (i) {
      if (nodes[i].name === "data") dataIndex = i;
      if (nodes[i].camera !== undefined) cameraIndex = i;
    });
    var lightDefs = (json.extensions && json.extensions.KHR_lights_punctual &&
                     json.extensions.KHR_lights_punctual.lights) || [];
    function render() { view.render(); }

    // The data, turned by the mouse about the view's centre.
    var pivot = new THREE.Group(), data = new THREE.Group();
    data.matrixAutoUpdate = false;
    data.matrix.copy(matrixOf(nodes[dataIndex]));
    pivot.add(data);
    scene.add(pivot);

    function lightNode(node) {
      var def = lightDefs[node.extensions.KHR_lights_punctual.light];
      if (def.type === "point") {
        // light3d(x, y, z): no attenuation (decay 0, unlimited range), at
        // the node's translation in its parent's (data or eye) coordinates.
        var point = new THREE.PointLight(color3(def.color), def.intensity || 1, 0, 0);
        var t = node.translation || [0, 0, 0];
        point.position.set(t[0], t[1], t[2]);
        point.target = new THREE.Object3D();  // callers add a light's target
        return point;
      }
      var light = new THREE.DirectionalLight(color3(def.color), def.intensity || 1);
      // A glTF light shines along its node's -Z: put the light on +Z.
      var m = matrixOf(node), dir = new THREE.Vector3(m.elements[8], m.elements[9], m.elements[10]);
      light.position.copy(dir);
      return light;
    }

    // Labels face the screen at a fixed pixel size and are hidden behind
    // nearer shapes, as the device draws them: sprites of a canvas, placed
    // and scaled before each render. As the device places text (rgl's rule,
    // vtk/TextLabels.cpp): the baseline starts adj[0] of the width left of
    // the anchor and adj[1] of the font's ascender below it, the anchor
    // rounded down to a pixel so that the glyphs' texels meet the pixels.
    function addLabel(text, at, color, fontSize, adj, fontSpec) {
      var ratio = window.devicePixelRatio || 1, canvas = document.createElement("canvas");
      var ctx = canvas.getContext("2d"), font = cssFont(fontSpec, fontSize * ratio), pad = 1;
      ctx.font = font;
      var m = ctx.measureText(text);
      var ascent = m.fontBoundingBoxAscent || 0.93 * fontSize * ratio;
      var descent = m.fontBoundingBoxDescent || 0.24 * fontSize * ratio;
      var w = Math.max(1, Math.ceil(m.width)) + 2 * pad, h = Math.ceil(ascent) + Math.ceil(descent) + 2 * pad;
      canvas.width = w; canvas.height = h;
      ctx.font = font;
      ctx.textBaseline = "alphabetic";
      ctx.fillStyle = cssColor(color);
      ctx.fillText(text, pad, pad + Math.ceil(ascent));
      var tex = new THREE.CanvasTexture(canvas);
      tex.minFilter = THREE.LinearFilter;
      tex.generateMipmaps = false;
      var sprite = new THREE.Sprite(new THREE.SpriteMaterial({ map: tex, transparent: true,
        depthWrite: false, sizeAttenuation: false }));
      sprite.name = "label";
      scene.add(sprite);
      var label = { sprite: sprite, at: at, width: w / ratio, height: h / ratio };
      // The anchor in the canvas, whole pixels from its bottom-left corner.
      // The device measures the text's box (VTK's metrics): its ink's
      // width and its ink's height above the baseline, one pixel more.
      var inkWidth = (m.actualBoundingBoxLeft || 0) + (m.actualBoundingBoxRight || m.width) + INK_PAD_X;
      var inkAscent = m.actualBoundingBoxAscent === undefined ? ascent : m.actualBoundingBoxAscent + INK_PAD_Y * ratio;
      label.setAdj = function (a) {
        var ox = pad + Math.round(a[0] * inkWidth);
        var oy = pad + Math.ceil(descent) + Math.round(a[1] * inkAscent) + LABEL_RAISE * ratio;
        sprite.center.set(ox / w, oy / h);
      };
      label.setAdj(adj);
      state.labels.push(label);
      return label;
    }

    // Floating margin text (mtext3d(), title3d()): moved with the ticks'
    // edges of bbox3d() as the view turns (placeMargins()).
    var marginLabels = [];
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
            var label = addLabel(text, new THREE.Vector3(pos.getX(k), pos.getY(k), pos.getZ(k)),
                     [col.getX(k), col.getY(k), col.getZ(k), 1], ne.fontSize || 16, ne.adj || [0.5, 0.5],
                     ne.font);
            if (ne.margin) marginLabels.push({ label: label, edge: ne.margin, coord: ne.margin.coords[k] });
          });
        }
      } else if (node.extensions && node.extensions.KHR_lights_punctual) {
        var l = lightNode(node);
        data.add(l);
        data.add(l.target);
      }
    });

    // The bbox: the far faces as the device chooses them (by the view
    // direction, in perspective too: with the eye between a pair of faces
    // both would be far faces for the eye point, and RGL draws one), lit
    // from inside (both sides, as the device's two-sided lighting).
    if (extras.bbox) {
      var b = extras.bbox, lo = b.box.lo, hi = b.box.hi;
      var boxGeo = new THREE.BufferGeometry();
      // Pushed back a little, as VTK resolves coincident topology: lines
      // and points on a face stay in front of it.
      var boxParams = { color: color3(b.color), side: THREE.DoubleSide,
        polygonOffset: true, polygonOffsetFactor: 1, polygonOffsetUnits: 1,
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
      box.name = "bbox";
      box.userData.fog = b.fog !== false;
      data.add(box);
      // Ticks and labels go on one contour edge per axis, the one nearest
      // the viewer, chosen again when the view turns (as the device does,
      // model/BBox.cpp's chooseEdges).
      var tickGeo = new THREE.BufferGeometry();
      var ticks = new THREE.LineSegments(tickGeo, new THREE.LineBasicMaterial({ color: color3(b.tickColor) }));
      ticks.userData.fog = false;  // the device fogs the box's faces only
      data.add(ticks);
      var axisLabels = b.axes.map(function (axis) {
        return axis.labels.map(function (text) {
          return addLabel(text, new THREE.Vector3(), b.tickColor, b.fontSize || 14, [0.5, 0.5], b.font);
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
      var lastKey = null, lastFaces = null;
      // bbox3d()'s ticks as the device draws them (model::chooseRglEdges,
      // BBoxActor's buildRglTicks): the back faces' edges in rgl's corner
      // order; of each axis's candidate edges (b.axes[a].edges: from, to,
      // tick axis, tick sign) one that a back face runs along one way only,
      // nearest the viewer on the box widened by `expand`; ticks of the
      // axis's mark length along the tick direction, labels twice as far,
      // their adj following where that direction points on the screen.
      var RGL_SIDES = [[4, [0, 2, 3, 1]], [5, [4, 5, 7, 6]], [0, [4, 6, 2, 0]],
                       [1, [5, 1, 3, 7]], [2, [0, 1, 5, 4]], [3, [6, 7, 3, 2]]];
      function rglTicks(d3, r3, u3, tie) {
        var adj = [], k, a;
        for (k = 0; k < 64; k++) adj.push(0);
        RGL_SIDES.forEach(function (side) {
          a = side[0] >> 1;
          var outward = (side[0] % 2) ? d3[a] : -d3[a];
          if (Math.abs(outward) <= tie) outward = (side[0] % 2) ? r3[a] : -r3[a];
          if (outward >= 0) return;  // a front face
          for (k = 0; k < 4; k++) adj[8 * side[1][k] + side[1][(k + 1) % 4]] = 1;
        });
        var ex = b.expand === undefined ? 1 : b.expand;
        var wide = function (k) {
          return corner(k).map(function (v, i) { var c = (lo[i] + hi[i]) / 2; return c + (v - c) * ex; });
        };
        var choice = [], adjs = [];
        for (a = 0; a < 3; a++) {
          var best = Infinity, pick = null;
          (b.axes[a].edges || []).forEach(function (e) {
            if (!adj[8 * e[0] + e[1]] || adj[8 * e[1] + e[0]]) return;
            var p = wide(e[0]), q = wide(e[1]);
            var dd = -(d3[0] * (p[0] + q[0]) + d3[1] * (p[1] + q[1]) + d3[2] * (p[2] + q[2])) / 2;
            if (dd < best) { best = dd; pick = e; }
          });
          choice.push(pick);
          var ax = 0.5;
          if (pick) {
            var sx = pick[3] * r3[pick[2]], sy = pick[3] * u3[pick[2]];
            if (Math.abs(sx) > Math.abs(sy)) {
              ax = Math.abs(sy) / Math.abs(sx) / 2;
              if (sx < 0) ax = 1 - ax;
            }
          }
          adjs.push(ax);
        }
        var key = JSON.stringify(choice) + adjs.map(function (v) { return v.toFixed(3); }).join(",");
        if (key === lastKey) return;
        placeMargins(choice);
        lastKey = key;
        var pts = [];
        for (a = 0; a < 3; a++) {
          var e = choice[a];
          axisLabels[a].forEach(function (l) { l.sprite.visible = e !== null; l.setAdj([adjs[a], 0.5]); });
          if (!e) continue;
          var dir = [0, 0, 0];
          dir[e[2]] = e[3] * b.marks[e[2]];
          var base = corner(e[0]);
          b.axes[a].at.forEach(function (v, n) {
            var p0 = base.slice();
            p0[a] = v;
            pts.push(p0[0], p0[1], p0[2], p0[0] + dir[0], p0[1] + dir[1], p0[2] + dir[2]);
            axisLabels[a][n].at.set(p0[0] + 2 * dir[0], p0[1] + 2 * dir[1], p0[2] + 2 * dir[2]);
          });
        }
        tickGeo.setAttribute("position", new THREE.Float32BufferAttribute(pts, 3));
        tickGeo.computeBoundingSphere();
      }
      // As the device places floating margin text (model::marginPoint): on
      // the edge the ticks of its axis are on, `signs` +1 on the ticks' side
      // of the box and -1 opposite, `line` marks out along the ticks'
      // direction and `level` along the third axis; hidden while the view
      // gives the axis no tick edge.
      function placeMargins(choice) {
        marginLabels.forEach(function (m) {
          var a = m.edge.coord, pick = choice[a];
          m.label.sprite.visible = pick !== null;
          if (!pick) return;
          var side = [0, 0, 0], k;
          for (k = 0; k < 3; k++) side[k] = k === a ? 0 : m.edge.signs[k] * ((pick[0] >> k) & 1 ? 1 : -1);
          var lineAxis = pick[2], levelAxis = 3 - a - lineAxis, c = m.coord, p = [0, 0, 0];
          p[a] = c[0] === null ? (lo[a] + hi[a]) / 2 : c[0] === "lo" ? lo[a] : c[0] === "hi" ? hi[a] : c[0];
          [[lineAxis, c[1]], [levelAxis, c[2]]].forEach(function (q) {
            var ax = q[0];
            p[ax] = (side[ax] > 0 ? hi[ax] : lo[ax]) + q[1] * b.marks[ax] * side[ax];
          });
          m.label.at.set(p[0], p[1], p[2]);
        });
      }
      state.beforeRender.push(function () {
        var inv = new THREE.Matrix4().copy(data.matrixWorld).invert();
        var towards = new THREE.Vector3(0, 0, 1).applyQuaternion(camera.quaternion)
          .transformDirection(inv);
        // Edge-on within rounding counts as exactly edge-on (the lo face
        // drawn, as RGL): the camera's matrices carry rounding errors.
        var t3 = [towards.x, towards.y, towards.z].map(function (v) { return Math.abs(v) < 1e-9 ? 0 : v; });
        var adj = [], a, k, faceKey = "", quads = [], seen, drawn;
        if (b.rglStyle) {
          // bbox3d() (model::chooseRglEdges): back faces by the eye's z axis
          // as a covector in data coordinates, an edge-on face by its x axis;
          // with drawFront every face is drawn.
          var pull = new THREE.Matrix3().setFromMatrix4(data.matrixWorld).transpose();
          var depth = new THREE.Vector3(0, 0, 1).applyQuaternion(camera.quaternion).applyMatrix3(pull);
          var right = new THREE.Vector3(1, 0, 0).applyQuaternion(camera.quaternion).applyMatrix3(pull);
          var up = new THREE.Vector3(0, 1, 0).applyQuaternion(camera.quaternion).applyMatrix3(pull);
          var tie = 1e-9 * Math.max(depth.length(), 1e-300);
          var d3 = [depth.x, depth.y, depth.z], r3 = [right.x, right.y, right.z], u3 = [up.x, up.y, up.z];
        }
        for (k = 0; k < 64; k++) adj.push(0);
        for (a = 0; a < 3; a++) {
          if (b.rglStyle) {
            var outward = Math.abs(d3[a]) <= tie ? r3[a] : d3[a];  // of the hi face
            seen = [outward > 0, outward < 0];
            drawn = b.drawFront ? [true, true] : seen;
          } else {
            seen = drawn = [t3[a] >= 0, t3[a] < 0];
          }
          for (var sd = 0; sd < 2; sd++) {
            faceKey += drawn[sd] ? "1" : "0";
            var f = face(a, sd);
            if (drawn[sd]) [0, 1, 2, 0, 2, 3].forEach(function (v) { quads.push.apply(quads, corner(f[v])); });
            if (!seen[sd]) continue;
            for (k = 0; k < 4; k++) adj[8 * f[k] + f[(k + 1) % 4]] = 1;
          }
        }
        if (faceKey !== lastFaces) {
          lastFaces = faceKey;
          boxGeo.setAttribute("position", new THREE.Float32BufferAttribute(quads, 3));
          boxGeo.computeVertexNormals();
          boxGeo.computeBoundingSphere();
        }
        if (b.rglStyle) {
          rglTicks(d3, r3, u3, tie);
          return;
        }
        var edges = [null, null, null], best = [Infinity, Infinity, Infinity];
        for (var i = 0; i < 8; i++) for (var j = 0; j < 8; j++) {
          if (!adj[8 * i + j] || adj[8 * j + i]) continue;
          var x = i ^ j;
          a = x === 1 ? 0 : x === 2 ? 1 : x === 4 ? 2 : -1;
          if (a < 0) continue;
          var p = corner(i), q = corner(j), mid = [(p[0] + q[0]) / 2, (p[1] + q[1]) / 2, (p[2] + q[2]) / 2];
          var score = -(mid[0] * t3[0] + mid[1] * t3[1] + mid[2] * t3[2]);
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

    // Fog (bg3d(fog = )) as the device computes it (vtk/ShadingCode.cpp):
    // the factor of the eye distance between the camera's near and far
    // planes, mixed with the background's colour; three.js's own linear fog
    // is a smoothstep and it has no "exp", so its fog chunk is replaced.
    if (extras.fog && extras.fog !== "none") {
      scene.fog = new THREE.Fog(state.background.clone(), camera.near, camera.far);
      scene.traverse(function (obj) {
        if (!obj.material) return;
        var on = obj.name === "label" ? false :
          obj.userData.fog === undefined ? true : obj.userData.fog;
        fogMaterial(obj.material, extras.fog, on);
      });
    } else {
      scene.traverse(function (obj) { if (obj.material) obj.material.fog = false; });
    }

    // The background sphere (bg3d(sphere = TRUE)): the unit sphere around a
    // camera at its centre that looks the way the scene's camera looks (in
    // the data's directions) with the same angle (60 degrees for an
    // orthographic view), lit by the subscene's lights, drawn first.
    var sphereView = null;
    if (extras.sphere && extras.sphere.mesh !== undefined) {
      var sphereScene = new THREE.Scene(), sphereCamera = new THREE.PerspectiveCamera(60, 1, 0.01, 10);
      var ball = makeObject(gltf, extras.sphere.mesh, lightDefs, render);
      ball.material.side = THREE.BackSide;
      ball.material.fog = false;
      var sphereTurn = new THREE.Group();
      sphereTurn.add(ball);
      sphereScene.add(sphereTurn);
      sphereScene.add(sphereCamera);
      (cnode.children || []).forEach(function (i) {
        var l = lightNode(nodes[i]);
        sphereCamera.add(l);
        sphereCamera.add(l.target);
      });
      (nodes[dataIndex].children || []).forEach(function (i) {
        var node = nodes[i];
        if (node.extensions && node.extensions.KHR_lights_punctual) {
          var l = lightNode(node);
          sphereTurn.add(l);
          sphereTurn.add(l.target);
        }
      });
      sphereView = { scene: sphereScene, camera: sphereCamera, turn: sphereTurn };
    }

    state.scene = scene; state.camera = camera; state.pivot = pivot;
    state.data = data; state.focal = focal;
    // The viewport, w x h pixels, starts at (x, y) from the bottom left.
    state.resize = function (x, y, w, h) {
      w = Math.max(1, w); h = Math.max(1, h);
      state.rect = { x: x, y: y, width: w, height: h };
      var aspect = w / h;
      if (camera.isPerspectiveCamera) {
        // The device's angle spans the viewport's smaller side.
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
      if (sphereView) {
        sphereView.camera.fov = camera.isPerspectiveCamera ? camera.fov : 60;
        sphereView.camera.aspect = aspect;
        sphereView.camera.updateProjectionMatrix();
      }
      state.width = w; state.height = h;
    };
    state.draw = function () {
      var r = state.rect;
      renderer.setViewport(r.x, r.y, r.width, r.height);
      renderer.setScissor(r.x, r.y, r.width, r.height);
      renderer.setScissorTest(true);
      // Without a background of its own a subscene is drawn over the
      // picture below it: neither colour nor depth is cleared (the device's).
      if (state.ownBackground) {
        renderer.setClearColor(state.background, 1);
        renderer.clear(true, true, true);
      }
      scene.updateMatrixWorld(true);
      camera.updateProjectionMatrix();
      if (sphereView) {
        // The sphere turns with the data (the pivot and the model matrix),
        // never moves with them.
        var turn = new THREE.Matrix4().extractRotation(data.matrixWorld);
        var look = new THREE.Matrix4().extractRotation(camera.matrixWorld);
        sphereView.camera.quaternion.setFromRotationMatrix(look);
        sphereView.turn.quaternion.setFromRotationMatrix(turn);
        sphereView.camera.zoom = camera.isPerspectiveCamera ? camera.zoom : 1;
        sphereView.camera.updateProjectionMatrix();
        sphereView.scene.updateMatrixWorld(true);
        renderer.render(sphereView.scene, sphereView.camera);
        renderer.clear(false, true, false);
      }
      state.beforeRender.forEach(function (f) { f(); });
      var e = camera.projectionMatrix.elements;
      var ratio = window.devicePixelRatio || 1, pw = state.width * ratio, ph = state.height * ratio;
      state.labels.forEach(function (l) {
        var v = l.at.clone().applyMatrix4(data.matrixWorld).project(camera);
        if (Math.abs(v.x) < 10 && Math.abs(v.y) < 10) {
          v.x = 2 * Math.floor((v.x + 1) / 2 * pw) / pw - 1;
          v.y = 2 * Math.floor((v.y + 1) / 2 * ph) / ph - 1;
        }
        l.sprite.position.copy(v.unproject(camera));
        // Without size attenuation a sprite of scale s spans P s of the
        // normalised screen (2 across): this gives its size in pixels.
        l.sprite.scale.set(2 * l.width / (e[0] * state.width), 2 * l.height / (e[5] * state.height), 1);
      });
      renderer.render(scene, camera);
    };
    return state;
  }

  // The GLSL that mixes the fog in (model::fogFactor()): f = 1 is no fog.
  function fogMaterial(material, type, on) {
    material.fog = on;
    if (!on) return;
    var z = "vFogDepth", f = type === "linear" ? "(fogFar - " + z + ") / (fogFar - fogNear)" :
      type === "exp" ? "exp(-" + z + " / fogFar)" : "exp(-(" + z + " / fogFar) * (" + z + " / fogFar))";
    material.onBeforeCompile = function (shader) {
      shader.fragmentShader = shader.fragmentShader.replace("#include <fog_fragment>",
        "#ifdef USE_FOG\n  gl_FragColor.rgb = mix(fogColor, gl_FragColor.rgb, clamp(" + f +
        ", 0.0, 1.0));\n#endif");
    };
    material.customProgramCacheKey = function () { return "rglvtk-fog-" + type; };
  }

  // The widget: every subscene of the scene in one canvas, parents first.
  function build(el, x) {
    THREE.ColorManagement.enabled = false;  // colours as rgl gives them, unconverted
    var renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true, alpha: false });
    renderer.outputColorSpace = THREE.LinearSRGBColorSpace;
    renderer.useLegacyLights = true;  // OpenGL's light intensities, as the device's
    renderer.setPixelRatio(window.devicePixelRatio || 1);
    renderer.autoClear = false;
    el.style.position = "relative";
    el.style.overflow = "hidden";
    el.innerHTML = "";
    el.appendChild(renderer.domElement);
    renderer.domElement.style.display = "block";
    var view = { el: el, renderer: renderer, renders: 0, subscenes: [],
                 windowWidth: x.width, windowHeight: x.height };
    view.render = function () {
      view.subscenes.forEach(function (s) {
        // Subscenes sharing a model (or projection) source share its turn
        // (zoom): the mouse changes the source's.
        s.pivot.quaternion.copy((view.subscenes.byId[s.model] || s).turn);
        s.camera.zoom = (view.subscenes.byId[s.projection] || s).zoom;
        s.draw();
      });
      renderer.setScissorTest(false);
      view.renders++;
    };
    view.subscenes.byId = {};
    (x.subscenes || []).forEach(function (sub) {
      var s = buildSubscene(view, sub);
      s.turn = new THREE.Quaternion();
      s.zoom = 1;
      view.subscenes.push(s);
      view.subscenes.byId[s.id] = s;
    });
    view.resize = function (w, h) {
      w = Math.max(1, w); h = Math.max(1, h);
      renderer.setSize(w, h, true);
      var sx = w / Math.max(1, view.windowWidth), sy = h / Math.max(1, view.windowHeight);
      view.subscenes.forEach(function (s) {
        var v = s.viewport, x0 = Math.round(v[0] * sx), y0 = Math.round(v[1] * sy);
        s.resize(x0, y0, Math.round((v[0] + v[2]) * sx) - x0, Math.round((v[1] + v[3]) * sy) - y0);
      });
      view.width = w; view.height = h;
      view.render();
    };
    // The root's parts, for scripts.
    var root = view.subscenes[0];
    if (root) { view.camera = root.camera; view.pivot = root.pivot; view.scene = root.scene; }
    attachMouse(view);
    return view;
  }

  // Left drag: a virtual trackball about the view's centre; wheel and right
  // drag: zoom (camera.zoom, which scales the frustum as rgl's zoom does).
  // Each acts on the subscene under the mouse where the drag began (the
  // last drawn whose viewport holds it, as the device chooses), on the
  // subscenes its viewpoint comes from.
  function attachMouse(view) {
    var canvas = view.renderer.domElement, last = null, button = 0, target = null;
    canvas.addEventListener("contextmenu", function (e) { e.preventDefault(); });
    function subsceneAt(x, y) {
      // On the canvas's edge (or an event without a position): the nearest pixel.
      var r = canvas.getBoundingClientRect(), found = null;
      var px = Math.min(Math.max(x - r.left, 0), r.width - 1), py = Math.min(Math.max(r.bottom - y, 0), r.height - 1);
      view.subscenes.forEach(function (s) {
        var v = s.rect;
        if (px >= v.x && px < v.x + v.width && py >= v.y && py < v.y + v.height) found = s;
      });
      return found;
    }
    function ball(x, y) {
      var r = canvas.getBoundingClientRect(), v = target.rect;
      var cx = x - r.left - v.x, cy = (r.bottom - y) - v.y;
      var px = (2 * cx - v.width) / v.width, py = (2 * cy - v.height) / v.height;
      var d = px * px + py * py;
      return new THREE.Vector3(px, py, d < 1 ? Math.sqrt(1 - d) : 0).normalize();
    }
    canvas.addEventListener("mousedown", function (e) {
      target = subsceneAt(e.clientX, e.clientY);
      if (!target) return;
      button = e.button;
      last = button === 0 ? ball(e.clientX, e.clientY) : e.clientY;
      e.preventDefault();
    });
    window.addEventListener("mouseup", function () { last = null; });
    window.addEventListener("mousemove", function (e) {
      if (last === null || !target) return;
      if (button === 0) {
        var now = ball(e.clientX, e.clientY);
        var axis = new THREE.Vector3().crossVectors(last, now);
        var angle = Math.acos(Math.min(1, Math.max(-1, last.dot(now))));
        if (axis.lengthSq() > 1e-12 && angle > 0) {
          // The axis is in the camera's frame: turn it into the world's.
          axis.normalize().applyQuaternion(target.camera.quaternion);
          var q = new THREE.Quaternion().setFromAxisAngle(axis, angle);
          (view.subscenes.byId[target.model] || target).turn.premultiply(q);
        }
        last = now;
      } else {
        zoomBy(target, Math.exp((e.clientY - last) / 200));
        last = e.clientY;
      }
      view.render();
    });
    function zoomBy(s, f) {
      var p = view.subscenes.byId[s.projection] || s;
      p.zoom = Math.min(100, Math.max(0.01, p.zoom / f));
    }
    canvas.addEventListener("wheel", function (e) {
      var s = subsceneAt(e.clientX, e.clientY);
      if (!s) return;
      zoomBy(s, Math.exp(e.deltaY / 500));
      view.render();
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
