// The run report's script (report.html): draws the whole page from the run's data, the JSON
// of testbed::ReportData in #report-data (testbed/include/testbed/report.h). Nothing here
// scores: wrong edges, false closures, places per node and visit distances are the
// scorer's; the page only looks them up and draws them. Ridge data is drawn from each
// ridge's own description (RidgeData::Describe: a summary, bar charts, item lists).
(function () {
  'use strict';
  const D = JSON.parse(document.getElementById('report-data').textContent);
  const SVG_NS = 'http://www.w3.org/2000/svg';
  const COLORS = ['#1f5fa8', '#d9822b', '#2a9d4b', '#8e44ad', '#7f7f7f', '#b8860b'];

  // ---- DOM and text helpers -------------------------------------------------------------

  // An element with attributes ("text" sets its text) and children (nodes, strings, arrays).
  function make(ns, tag, attrs, children) {
    const e = ns ? document.createElementNS(ns, tag) : document.createElement(tag);
    for (const [k, v] of Object.entries(attrs || {})) {
      if (v === null || v === undefined || v === false) continue;
      if (k === 'text') e.textContent = String(v);
      else e.setAttribute(k, v === true ? '' : String(v));
    }
    add(e, children);
    return e;
  }
  function add(e, children) {
    if (children === null || children === undefined) return e;
    for (const c of Array.isArray(children) ? children : [children]) {
      if (c === null || c === undefined || c === false) continue;
      e.appendChild(typeof c === 'object' ? c : document.createTextNode(String(c)));
    }
    return e;
  }
  const h = (tag, attrs, children) => make(null, tag, attrs, children);
  const s = (tag, attrs, children) => make(SVG_NS, tag, attrs, children);

  // `v` with `d` decimals; never "-0.000"; a dash when not a number.
  function fmt(v, d) {
    if (d === undefined) d = 3;
    if (typeof v !== 'number' || !isFinite(v)) return '—';
    let t = v.toFixed(d);
    if (/^-0(\.0*)?$/.test(t)) t = t.slice(1);
    return t;
  }
  const yesNo = (v) => (v === true ? 'yes' : v === false ? 'no' : '—');
  const td = (content, num, cls) => h('td', {class: [num ? 'num' : '', cls || ''].join(' ').trim() || null}, content);
  const th = (text) => h('th', {text: text});
  const row = (cells) => h('tr', {}, cells);
  function table(id, headers, rows, cls) {
    return h('table', {id: id, class: cls}, [row(headers.map(th))].concat(rows));
  }
  const nodeButton = (id) => h('button', {type: 'button', class: 'node-link', 'data-show-node': id, text: 'node ' + id});

  // ---- The data, indexed ----------------------------------------------------------------

  const score = D.methods[0].score;
  const truthOf = new Map(D.truth.map((t) => [t.step, t]));
  const stepOf = new Map(D.steps.map((st) => [st.step, st]));
  const scoredOf = new Map(D.scored_nodes.map((n) => [n.node, n]));
  const nodes = D.nodes;
  const nNodes = nodes.length;
  const wrong = new Set(score.wrong_edges.map((w) => w.from + '>' + w.to));
  const falseAt = new Map(score.false_matches.map((f) => [f.step + '@' + f.node, f]));
  const createdPose = (i) => (i >= 0 && i < nNodes ? truthOf.get(nodes[i].created_step) : undefined);
  const eventOf = (step) => (stepOf.has(step) ? stepOf.get(step).event : null);
  const isWrong = (e) => e.kind !== 'self_loop' && wrong.has(e.from + '>' + e.to);

  // ---- The floor plan and the map -------------------------------------------------------

  // Node positions: creation poses, or a row under the plan for nodes without ground truth.
  function mapSvg() {
    const plan = D.plan;
    let x0 = Infinity, x1 = -Infinity, y0 = Infinity, y1 = -Infinity;
    const extend = (x, y) => {
      x0 = Math.min(x0, x); x1 = Math.max(x1, x); y0 = Math.min(y0, y); y1 = Math.max(y1, y);
    };
    // A real run's ground-truth trajectory (`splintr score`; absent for a simulated world).
    const trajectory = plan.trajectory || [];
    plan.places.forEach((p) => extend(p.x, p.y));
    plan.walls.forEach((w) => { extend(w[0], w[1]); extend(w[2], w[3]); });
    trajectory.forEach((p) => extend(p[0], p[1]));
    D.truth.forEach((t) => extend(t.x, t.y));
    if (x0 > x1) { x0 = y0 = 0; x1 = y1 = 10; }
    const xy = nodes.map((n, i) => {
      const p = createdPose(i);
      return p ? [p.x, p.y] : null;
    });
    const unplaced = xy.some((p) => p === null);
    if (unplaced) {
      // 1 m apart, from 1.5 m under the plan.
      const cols = Math.max(1, Math.floor(x1 - x0) + 1);
      let k = 0;
      xy.forEach((p, i) => {
        if (p) return;
        xy[i] = [x0 + (k % cols), y0 - 1.5 - Math.floor(k / cols)];
        ++k;
      });
      xy.forEach((p) => extend(p[0], p[1]));
    }
    // World (REP-103: x east, y north, metres) to pixels (y down).
    const xMin = x0 - 0.5, yMax = y1 + 0.5, spanX = x1 - x0 + 1, spanY = y1 - y0 + 1, margin = 30;
    const scale = Math.min(80, Math.max(4, Math.min(760 / spanX, 640 / spanY)));
    const width = Math.ceil(spanX * scale + 2 * margin), height = Math.ceil(spanY * scale + 2 * margin + 30);
    const X = (x) => margin + (x - xMin) * scale, Y = (y) => margin + (yMax - y) * scale;
    const pt = (x, y) => fmt(X(x), 1) + ',' + fmt(Y(y), 1);
    const svg = s('svg', {id: 'map', class: 'mapbox', width: width, height: height, viewBox: '0 0 ' + width + ' ' + height,
                          role: 'img'}, s('title', {text: 'map over the floor plan'}));
    // Floor, walls, doors.
    const path = (id, segs, attrs) => {
      if (segs.length) add(svg, s('path', Object.assign({id: id, d: segs.join('')}, attrs)));
    };
    path('plan-floor', plan.floor.map((t) => 'M' + pt(t[0], t[1]) + 'L' + pt(t[2], t[3]) + 'L' + pt(t[4], t[5]) + 'Z'),
         {fill: '#efe9dc', stroke: '#efe9dc', 'stroke-width': 0.5});
    path('plan-walls', plan.walls.map((w) => 'M' + pt(w[0], w[1]) + 'L' + pt(w[2], w[3])),
         {fill: 'none', stroke: '#777', 'stroke-width': 1.5});
    path('plan-doors', plan.doors.map((w) => 'M' + pt(w[0], w[1]) + 'L' + pt(w[2], w[3])),
         {fill: 'none', stroke: '#8b5a2b', 'stroke-width': 3});
    // The trajectory under the place graph: there are no walls, so the map sits on it.
    if (trajectory.length) {
      add(svg, s('polyline', {id: 'trajectory', fill: 'none', stroke: '#d9b77a', 'stroke-width': 3, 'stroke-linejoin': 'round',
                              points: trajectory.map((p) => pt(p[0], p[1])).join(' ')},
        s('title', {text: 'ground-truth trajectory (' + trajectory.length + ' points)'})));
    }
    // The ground-truth place graph and the props.
    const placeOf = new Map(plan.places.map((p) => [p.id, p]));
    const places = add(s('g', {id: 'truth-places'}), plan.place_edges.filter(([a, b]) => placeOf.has(a) && placeOf.has(b))
      .map(([a, b]) => s('line', {x1: fmt(X(placeOf.get(a).x), 1), y1: fmt(Y(placeOf.get(a).y), 1), x2: fmt(X(placeOf.get(b).x), 1),
                                  y2: fmt(Y(placeOf.get(b).y), 1), stroke: '#b9c7d6', 'stroke-width': 1})));
    plan.places.forEach((p) => add(places, s('circle', {cx: fmt(X(p.x), 1), cy: fmt(Y(p.y), 1), r: 2, fill: '#9fb3c8'},
      s('title', {text: 'place ' + p.id + ' (' + p.corridor + ') x ' + fmt(p.x, 2) + ', y ' + fmt(p.y, 2)}))));
    add(svg, places);
    add(svg, s('g', {id: 'truth-props'}, plan.props.map((p) => s('rect', {x: fmt(X(p.x) - 2.5, 1), y: fmt(Y(p.y) - 2.5, 1),
      width: 5, height: 5, fill: '#6a9a3a'}, s('title', {text: p.name + ' (' + p.kind + ')' + (p.text ? ': ' + p.text : '')})))));
    // The driven route (ground truth), kidnaps marked.
    if (D.truth.length) {
      add(svg, s('polyline', {id: 'route', fill: 'none', stroke: '#999', 'stroke-width': 1, 'stroke-dasharray': '3,3',
                              points: D.truth.map((t) => pt(t.x, t.y)).join(' ')}));
      D.truth.filter((t) => t.kidnapped).forEach((t) => add(svg, s('path', {class: 'kidnap',
        d: 'M' + pt(t.x, t.y) + 'm-6,-6l12,12m0,-12l-12,12', stroke: '#8e44ad', 'stroke-width': 2.5},
        s('title', {text: 'kidnap: step ' + t.step + ' starts here'}))));
    }
    // Map edges (the scorer's wrong ones red), gently curved so an edge and its reverse stay
    // apart; then the false closures; then the nodes.
    const edges = add(svg, s('g', {id: 'map-edges'}));
    D.edges.forEach((e) => {
      if (e.kind === 'self_loop' || e.from < 0 || e.to < 0 || e.from >= nNodes || e.to >= nNodes) return;
      const bad = isWrong(e), loop = e.kind !== 'travel';
      const [xa, ya] = xy[e.from], [xb, yb] = xy[e.to];
      const mx = (X(xa) + X(xb)) / 2, my = (Y(ya) + Y(yb)) / 2, dx = X(xb) - X(xa), dy = Y(yb) - Y(ya);
      const bend = loop ? 0.18 : 0.06;
      add(edges, s('path', {class: 'map-edge' + (bad ? ' wrong' : ''), stroke: bad ? '#d62728' : '#1f5fa8',
        'stroke-width': bad ? 2.5 : 2, 'stroke-dasharray': loop ? '8,3' : null, fill: 'none',
        d: 'M' + pt(xa, ya) + 'Q' + fmt(mx - dy * bend, 1) + ',' + fmt(my + dx * bend, 1) + ' ' + pt(xb, yb)},
        s('title', {text: 'edge ' + e.from + ' → ' + e.to + ' (' + e.kind + ', step ' + e.step + ')' +
                          (bad ? ': wrong, the places are not neighbours' : '')})));
    });
    const closures = add(svg, s('g', {id: 'false-closures'}));
    score.false_matches.forEach((f) => {
      if (f.node < 0 || f.node >= nNodes) return;
      const [qx, qy] = f.step_xy, [nx, ny] = xy[f.node];
      add(closures, s('line', {class: 'false-closure', x1: fmt(X(qx), 1), y1: fmt(Y(qy), 1), x2: fmt(X(nx), 1), y2: fmt(Y(ny), 1),
                               stroke: '#d62728', 'stroke-width': 1.5, 'stroke-dasharray': '2,3'}));
      add(closures, s('circle', {cx: fmt(X(qx), 1), cy: fmt(Y(qy), 1), r: 3.5, fill: '#fff', stroke: '#d62728', 'stroke-width': 1.5},
        s('title', {text: 'false closure: step ' + f.step + ' matched node ' + f.node + ', ' + fmt(f.distance_m, 2) + ' m away'})));
    });
    const r = Math.min(12, Math.max(7, 0.28 * scale));
    const group = add(svg, s('g', {id: 'map-nodes'}));
    nodes.forEach((n, i) => {
      const sn = scoredOf.get(i);
      const places = sn ? sn.places.length : null;
      const [x, y] = xy[i];
      add(group, s('g', {class: 'map-node' + (places > 1 ? ' aliased' : ''), id: 'node-' + i, 'data-node': i, 'data-show-node': i}, [
        s('title', {text: 'node ' + i + ': created at step ' + n.created_step + ', ' + n.absorbed_steps.length + ' visit(s)' +
                          (places === null ? '' : ', ' + places + ' place(s)')}),
        s('circle', {cx: fmt(X(x), 1), cy: fmt(Y(y), 1), r: fmt(r, 1)}),
        s('text', {x: fmt(X(x), 1), y: fmt(Y(y) + 3.5, 1), 'text-anchor': 'middle', text: i})]));
    });
    // A scale bar (a round number of metres near 1/5 of the width) and the frame's axes.
    const want = (width - 2 * margin) / scale / 5;
    let bar = 1;
    [1, 2, 5, 10, 20, 50, 100].forEach((c) => { if (c <= want) bar = c; });
    const by = height - 18, bx = margin;
    add(svg, s('g', {id: 'scale-bar'}, [
      s('rect', {x: fmt(bx, 1), y: fmt(by - 4, 1), width: fmt(bar * scale, 1), height: 4, fill: '#222'}),
      s('text', {x: fmt(bx + bar * scale + 6, 1), y: fmt(by, 1), 'font-size': 12, text: bar + ' m'})]));
    const ax = width - 60, ay = height - 14;
    add(svg, s('g', {id: 'axes', 'font-size': 11}, [
      s('path', {d: 'M' + ax + ',' + ay + 'h30m-5,-3l5,3l-5,3M' + ax + ',' + ay + 'v-30m-3,5l3,-5l3,5', stroke: '#222', fill: 'none'}),
      s('text', {x: ax + 33, y: ay + 4, text: 'x'}), s('text', {x: ax - 3, y: ay - 33, text: 'y'})]));
    return {svg: svg, width: width, unplaced: unplaced && nNodes > 0};
  }

  // ---- Ridge descriptions ---------------------------------------------------------------

  // A small bar chart of a histogram.
  function bars(values, colors, title) {
    const top = Math.max(0, ...values), bar = values.length > 60 ? 2 : 4, ht = 28;
    const svg = s('svg', {class: 'bars', width: values.length * bar, height: ht, role: 'img'},
                  [s('title', {text: title}), s('rect', {width: '100%', height: '100%', fill: '#f4f4f4'})]);
    values.forEach((v, i) => {
      const bh = top > 0 ? (v / top) * ht : 0;
      if (bh <= 0) return;
      add(svg, s('rect', {x: i * bar, y: fmt(ht - bh, 1), width: bar - (bar > 2 ? 1 : 0), height: fmt(bh, 1),
                          fill: colors ? colors[i] : '#555'}));
    });
    return svg;
  }

  // One ridge's description (summary, then bar charts and lists) as a table cell's content.
  function describe(d) {
    if (d === null || d === undefined) return h('span', {class: 'muted', text: 'not extracted'});
    const out = [h('span', {class: d.empty ? 'muted' : null, text: d.summary})];
    (d.parts || []).forEach((p) => {
      if (p.kind === 'bars') {
        out.push(h('div', {class: 'ridge-part'}, [p.label, bars(p.values, p.colors, p.label)]));
      } else if (p.kind === 'list') {
        out.push(h('div', {class: 'ridge-part'}, [p.label || null,
          h('ul', {}, p.items.map((it) => h('li', {}, p.quoted ? h('q', {text: it}) : it)))]));
      }
    });
    return out;
  }

  // ---- Node panels (thesis §6.2.2) -------------------------------------------------------

  function nodePanel(n, i) {
    const c = createdPose(i), sn = scoredOf.get(i);
    const falseCount = score.false_matches.filter((f) => f.node === i).length;
    const panel = h('section', {class: 'node-panel', id: 'panel-' + i, 'data-node': i, hidden: true}, [
      h('h3', {text: 'Node ' + i}),
      h('p', {text: 'Created at step ' + n.created_step +
                    (c ? ' at x ' + fmt(c.x, 2) + ' m, y ' + fmt(c.y, 2) + ' m (place ' + c.place + ')' : '') + '; ' +
                    n.absorbed_steps.length + ' later visit(s), ' + falseCount + ' of them false.'})]);
    // Every step of the node: its decision, place, the scorer's distance and verdict, and the
    // similarity the step's event recorded against the node.
    const steps = [n.created_step].concat(n.absorbed_steps);
    const rows = [];
    steps.forEach((st, k) => {
      const ev = eventOf(st), t = truthOf.get(st);
      const sc = ev && Array.isArray(ev.scores) ? ev.scores.find((x) => x.node === i) : undefined;
      const visit = sn && k > 0 ? sn.visits.find((v) => v.step === st) : undefined;
      const fm = falseAt.get(st + '@' + i);
      const distance = visit ? visit.distance_m : fm ? fm.distance_m : null;
      const bad = visit ? !visit.correct : !!fm;
      rows.push(row([td(st, true), td(k === 0 ? 'created' : 'visit'), td(ev && ev.decision ? ev.decision : '—'),
                     td(t ? t.place : '—', true),
                     td([distance === null ? '—' : fmt(distance, 2) + ' m', bad ? ' ' : null,
                         bad ? h('span', {class: 'bad', text: 'false'}) : null], true),
                     td(sc ? fmt(sc.total) : '—', true)]));
      if (sc && sc.ridges) {
        const parts = Object.entries(sc.ridges).map(([k2, v]) => k2 + ' ' + (typeof v === 'number' ? fmt(v, 2) : 'excluded'));
        if (parts.length) rows.push(h('tr', {class: 'ridge-sims'}, [h('td'), h('td', {colspan: 5, text: parts.join(', ')})]));
      }
    });
    add(panel, table(null, ['step', 'role', 'decision', 'place', 'distance', 'similarity to the node'], rows));
    // The frames of every step of the node.
    add(panel, h('h4', {text: 'Images'}));
    let any = false;
    steps.forEach((st, k) => {
      const frames = stepOf.has(st) ? stepOf.get(st).frames : [];
      if (!frames.length) return;
      any = true;
      const fm = falseAt.get(st + '@' + i);
      add(panel, h('figure', {}, [
        h('div', {class: 'frames'}, frames.map((f) => h('img', {alt: 'step ' + st + ' ' + f.view, title: f.view, src: f.image}))),
        h('figcaption', {}, ['step ' + st + (k === 0 ? ' (created the node)' : ' (visit)'),
          fm ? ' ' : null, fm ? h('span', {class: 'bad', text: 'false match, ' + fmt(fm.distance_m, 2) + ' m'}) : null])]));
    });
    if (!any) add(panel, h('p', {class: 'muted', text: "No frames for this node's steps."}));
    // The ridge data of each fingerprint the node keeps.
    if (!n.fingerprints.length) add(panel, h('p', {class: 'muted', text: 'No fingerprint (map.db missing).'}));
    n.fingerprints.forEach((fp) => {
      add(panel, h('h4', {text: 'Fingerprint of step ' + fp.step}));
      add(panel, table(null, ['ridge', 'count', 'data'],
        fp.ridges.map((r2) => row([td(r2.name), td(r2.count, true), td(describe(r2.description))]))));
    });
    return panel;
  }

  // ---- Precision-recall ----------------------------------------------------------------

  // Recall on x, precision on y, both [0, 1].
  function prPlot() {
    const m = D.methods, w = 520, l = 60, rt = 20, t = 20, b = 56 + 18 * m.length, ht = 330 + b;
    const pw = w - l - rt, ph = ht - t - b;
    const clamp = (v) => Math.min(1, Math.max(0, v));
    const X = (v) => fmt(l + clamp(v) * pw, 1), Y = (v) => fmt(t + (1 - clamp(v)) * ph, 1);
    const svg = s('svg', {id: 'pr-plot', width: w, height: ht, role: 'img', class: 'mapbox'},
                  s('title', {text: 'precision-recall curve'}));
    for (let i = 0; i <= 5; ++i) {
      const v = i / 5;
      add(svg, [s('line', {x1: X(v), y1: Y(0), x2: X(v), y2: Y(1), stroke: '#eee'}),
                s('line', {x1: X(0), y1: Y(v), x2: X(1), y2: Y(v), stroke: '#eee'}),
                s('text', {x: X(v), y: fmt(t + ph + 16, 0), 'font-size': 11, 'text-anchor': 'middle', text: fmt(v, 1)}),
                s('text', {x: l - 6, y: fmt(t + (1 - v) * ph + 4, 1), 'font-size': 11, 'text-anchor': 'end', text: fmt(v, 1)})]);
    }
    add(svg, [s('rect', {x: l, y: t, width: fmt(pw, 0), height: fmt(ph, 0), fill: 'none', stroke: '#444'}),
              s('text', {x: fmt(l + pw / 2, 0), y: fmt(t + ph + 34, 0), 'font-size': 13, 'text-anchor': 'middle', text: 'recall'}),
              s('text', {x: 16, y: fmt(t + ph / 2, 0), 'font-size': 13, 'text-anchor': 'middle',
                         transform: 'rotate(-90 16 ' + fmt(t + ph / 2, 0) + ')', text: 'precision'})]);
    // Curves, then the legend.
    m.forEach((method, k) => {
      const color = COLORS[k % COLORS.length], pr = method.score.pr_curve;
      if (pr.length > 1) {
        add(svg, s('polyline', {class: 'pr-curve', fill: 'none', stroke: color, 'stroke-width': 2,
                                points: pr.map((p) => X(p.recall) + ',' + Y(p.precision)).join(' ')}));
      }
      pr.forEach((p) => add(svg, s('circle', {cx: X(p.recall), cy: Y(p.precision), r: 3, fill: color},
        s('title', {text: method.name + ': threshold ' + fmt(p.threshold) + ', precision ' + fmt(p.precision) +
                          ', recall ' + fmt(p.recall)}))));
    });
    m.forEach((method, k) => {
      const color = COLORS[k % COLORS.length], ly = t + ph + 56 + 18 * k;
      add(svg, [s('line', {x1: l, y1: ly - 4, x2: l + 20, y2: ly - 4, stroke: color, 'stroke-width': 3}),
                s('text', {class: 'pr-legend', x: l + 26, y: ly, 'font-size': 12,
                           text: method.name + ': AUC ' + fmt(method.score.pr_auc) + ', R@100P ' + fmt(method.score.recall_at_100p) +
                                 (method.score.pr_curve.length ? '' : ' (no points)')})]);
    });
    return svg;
  }

  // ---- Tables ----------------------------------------------------------------------------

  // score.json's scalars in reading order: key, label, decimals (0: a count).
  const SCORE_ROWS = [
    ['steps', 'input steps', 0], ['nodes', 'map nodes', 0], ['edges', 'map edges (self-loops included)', 0],
    ['matches', 'matches (visits absorbed into existing nodes)', 0],
    ['correct_matches', 'correct matches (within tolerance)', 0], ['precision', 'match precision', 3],
    ['revisits', 'revisits (a node created earlier within tolerance)', 0],
    ['revisits_matched', 'of those, put at a node within tolerance', 0], ['recall', 'match recall', 3],
    ['loop_closures', 'loop closures', 0], ['loop_closures_correct', 'correct loop closures', 0],
    ['queries_with_revisit', 'queries with a revisit (threshold sweep)', 0],
    ['recall_at_100p', 'R@100P (recall at 100% precision)', 3], ['pr_auc', 'PR AUC', 3],
    ['places_per_node', 'places per node (aliasing)', 3], ['max_places_per_node', 'max places per node', 0],
    ['nodes_per_place', 'nodes per place (fragmentation)', 3], ['edges_scored', 'edges scored (self-loops left out)', 0],
    ['edge_precision', 'edge precision', 3], ['adjacencies_driven', 'ground-truth adjacencies driven', 0],
    ['adjacencies_mapped', 'of those, joined by a map edge', 0], ['edge_recall', 'edge recall', 3],
    ['image.queries_with_revisit', 'image level: queries with a revisit', 0],
    ['image.recall_at_100p', 'image level: R@100P', 3], ['image.pr_auc', 'image level: PR AUC', 3],
    ['image.top1_correct', 'image level: top-1 correct', 3]];
  // A score's value by a dotted key ("image.pr_auc").
  function valueOf(s, key) {
    return key.split('.').reduce((o, k) => (o === undefined || o === null ? undefined : o[k]), s);
  }

  function scoreTables(main) {
    add(main, h('h2', {text: 'Score'}));
    add(main, table('score-table', ['measure', 'key', 'SPLINTR'],
      SCORE_ROWS.map(([key, label, d]) => row([td(label), td(h('code', {text: key})), td(fmt(valueOf(score, key), d), true)]))));
    if (D.methods.length > 1) {
      add(main, h('h3', {text: 'Profiles and baselines side by side'}));
      add(main, table('baselines', ['measure'].concat(D.methods.map((m) => m.name)),
        SCORE_ROWS.map(([key, label, d]) => row([td(label)].concat(D.methods.map((m) => td(fmt(valueOf(m.score, key), d), true)))))));
    }
    // Per ground-truth corridor: the scorer's corridor scores, SPLINTR and each baseline.
    if (score.corridors && score.corridors.length) {
      add(main, h('h3', {text: 'Per corridor'}));
      const cols = [['steps', 0], ['nodes', 0], ['places_per_node', 2], ['max_places_per_node', 0],
                    ['loop_closures', 0], ['loop_closures_correct', 0], ['false_loop_closures', 0],
                    ['recall_at_100p', 3], ['pr_auc', 3], ['edge_precision', 3], ['edge_recall', 3]];
      const rows = [];
      D.methods.forEach((m) => (m.score.corridors || []).forEach((c) => {
        rows.push(h('tr', {class: 'corridor-row', 'data-corridor': c.corridor},
          [td(m.name), td(c.corridor)].concat(cols.map(([k, d]) => td(fmt(c[k], d), true)))));
      }));
      add(main, table('corridors', ['method', 'corridor'].concat(cols.map(([k]) => k.replace(/_/g, ' '))), rows));
    }
    // Expectations (they fail the run) and goals (reported only).
    const checks = D.expectations.map((e) => ['expect', e]).concat(D.goals.map((e) => ['goal', e]));
    if (checks.length) {
      add(main, h('h3', {text: 'Expectations and goals'}));
      add(main, table('expectations', ['kind', 'expectation', 'wanted', 'measured', 'result', 'detail'],
        checks.map(([kind, e]) => row([td(kind), td(e.name), td(fmt(e.wanted), true), td(fmt(e.measured), true),
                                       td(e.passed ? 'passed' : 'FAILED', false, e.passed ? 'good' : 'bad'), td(e.text)]))));
    }
    // False closures with both poses.
    add(main, h('h3', {text: 'False closures'}));
    if (!score.false_matches.length) add(main, h('p', {text: 'None.'}));
    else {
      add(main, table('false-matches', ['step', 'node', 'distance', 'step pose (x, y, place)', 'node creation pose (step: x, y, place)'],
        score.false_matches.map((f) => {
          const q = truthOf.get(f.step), n = f.node >= 0 && f.node < nNodes ? nodes[f.node] : null;
          const c = createdPose(f.node);
          return h('tr', {class: 'false-match', 'data-step': f.step}, [td(f.step, true), td(n ? nodeButton(f.node) : f.node),
            td(fmt(f.distance_m, 2) + ' m', true),
            td(fmt(f.step_xy[0], 2) + ', ' + fmt(f.step_xy[1], 2) + ', ' + (q ? q.place : '—')),
            td((n ? n.created_step : '?') + ': ' + fmt(f.node_xy[0], 2) + ', ' + fmt(f.node_xy[1], 2) + ', ' + (c ? c.place : '—'))]);
        })));
    }
    // Wrong edges: the scorer's list, with the map's kind and step of each.
    add(main, h('h3', {text: 'Wrong edges'}));
    if (!score.wrong_edges.length) add(main, h('p', {text: 'None.'}));
    else {
      add(main, table('wrong-edges', ['from', 'to', 'kind', 'added at step', 'places'], score.wrong_edges.map((w) => {
        const e = D.edges.find((x) => x.from === w.from && x.to === w.to);
        const link = (id) => (id >= 0 && id < nNodes ? nodeButton(id) : String(id));
        return row([td(link(w.from)), td(link(w.to)), td(e ? e.kind : '—'), td(e ? e.step : '—', true),
                    td(w.from_place + ' – ' + w.to_place)]);
      })));
    }
    // False loop closures.
    add(main, h('h3', {text: 'False loop closures'}));
    if (!score.false_loop_closures.length) add(main, h('p', {text: 'None.'}));
    else {
      add(main, table('false_loop_closures', ['step', 'node', 'distance', 'step x, y', 'node x, y'],
        score.false_loop_closures.map((f) => row([td(f.step, true), td(f.node >= 0 && f.node < nNodes ? nodeButton(f.node) : f.node),
          td(fmt(f.distance_m, 2) + ' m', true), td(fmt(f.step_xy[0], 2) + ', ' + fmt(f.step_xy[1], 2)),
          td(fmt(f.node_xy[0], 2) + ', ' + fmt(f.node_xy[1], 2))])), 'score-list'));
    }
    // Kidnaps.
    if (score.kidnaps.length) {
      add(main, h('h3', {text: 'Kidnaps'}));
      add(main, table('kidnaps', ['first step after', 'onto mapped ground', 'relocalized', 'steps to relocalize', 'wrong node first'],
        score.kidnaps.map((k) => row([td(k.step, true), td(yesNo(k.onto_mapped)), td(yesNo(k.relocalized)),
                                     td(k.steps_to_relocalize, true), td(yesNo(k.wrong_node_first))]))));
    }
    // The PR curve's points.
    add(main, h('details', {}, [h('summary', {text: 'PR curve points (' + score.pr_curve.length + ')'}),
      table('pr-points', ['threshold', 'precision', 'recall'],
        score.pr_curve.map((p) => row([td(fmt(p.threshold, 4), true), td(fmt(p.precision), true), td(fmt(p.recall), true)])))]));
  }

  // Every stop's views in route order (the runner's contact_sheet.jpg).
  function contactSheet(main) {
    if (!D.contact_sheet) return;
    add(main, h('h2', {text: 'The route, every stop'}));
    add(main, h('img', {id: 'contact-sheet', src: D.contact_sheet, alt: 'contact sheet of every stop\'s views',
                        style: 'max-width: 100%'}));
  }

  function timingTable(main) {
    add(main, h('h2', {text: 'Timing'}));
    const t = D.timing;
    if (!t) {
      add(main, h('p', {class: 'muted', text: 'timing.json is missing.'}));
      return;
    }
    // The baselines reuse SPLINTR's fingerprints: their stages are not in the total.
    let total = 0;
    t.seconds_per_step.forEach(([stage, sec]) => { if (stage.indexOf('baseline ') !== 0) total += sec; });
    add(main, table('timing', ['stage', 'seconds per step'],
      t.seconds_per_step.map(([stage, sec]) => row([td(stage), td(fmt(sec, 4), true)]))
        .concat([row([th('total (SPLINTR stages)'), td(h('b', {text: fmt(total, 4)}), true)])])));
    add(main, h('p', {class: 'muted', text: 'steps ' + t.steps + ', resumed_steps ' + t.resumed_steps +
                                             ', wall_seconds ' + fmt(t.wall_seconds)}));
  }

  function eventLog(main) {
    const withEvents = D.steps.filter((st) => st.event);
    if (!withEvents.length) return;
    add(main, h('details', {}, [h('summary', {text: 'Event log (' + withEvents.length + ' steps)'}),
      table('events', ['step', 'place', 'decision', 'node', 'best match', 'warnings'], withEvents.map((st) => {
        const e = st.event, t = truthOf.get(st.step);
        const best = Array.isArray(e.scores) && e.scores.length ? 'node ' + e.scores[0].node + ': ' + fmt(e.scores[0].total) : '—';
        const node = typeof e.node === 'number' && e.node >= 0 && e.node < nNodes ? nodeButton(e.node) : '—';
        return row([td(st.step, true), td(t ? t.place : '—', true), td(e.decision || '—'), td(node), td(best),
                    td((e.warnings || []).join(', '))]);
      }))]));
  }

  // ---- The page --------------------------------------------------------------------------

  function showNode(id) {
    let shown = false;
    document.querySelectorAll('.node-panel').forEach((p) => {
      const on = p.getAttribute('data-node') === String(id);
      p.hidden = !on;
      shown = shown || on;
    });
    document.querySelectorAll('.map-node').forEach((n) => n.classList.toggle('selected', n.getAttribute('data-node') === String(id)));
    document.getElementById('panel-hint').hidden = shown;
  }

  function build() {
    const main = document.getElementById('report');
    document.title = 'SPLINTR run: ' + D.scenario_name;
    add(main, h('h1', {text: 'SPLINTR run: ' + D.scenario_name}));
    add(main, h('p', {}, [D.plan.walls.length === 0 && D.plan.trajectory ? 'Ground truth ' : 'World ', h('b', {text: D.plan.world}), ', ' + score.steps + ' steps, ' + score.nodes + ' nodes, ' +
      score.edges + ' edges; match precision ' + fmt(score.precision) + ', R@100P ' + fmt(score.recall_at_100p) + ', PR AUC ' +
      fmt(score.pr_auc) + ', edge precision ' + fmt(score.edge_precision) + '.']));
    D.notes.forEach((n) => add(main, h('p', {class: 'note', text: n})));

    // The map and the node panels.
    const map = mapSvg();
    const wrongEdges = D.edges.filter(isWrong).length;
    // A real sequence's report (splintr score) has a trajectory and no walls.
    const overTrajectory = D.plan.trajectory && D.plan.trajectory.length > 0 && D.plan.walls.length === 0;
    add(main, [h('h2', {text: overTrajectory ? 'Map over the trajectory' : 'Map over the floor plan'}),
      h('p', {class: 'legend'}, [
        h('span', {}, [h('b', {style: 'color:#1f5fa8', text: '●'}), ' node at its creation pose (',
                       h('b', {style: 'color:#d9822b', text: '●'}), ' absorbed several places)']),
        h('span', {style: 'color:#1f5fa8', text: '— travel edge, - - loop edge'}),
        h('span', {style: 'color:#d62728', text: '— wrong edge'}),
        h('span', {style: 'color:#d62728', text: '┄ false closure (○ the step\'s true pose)'}),
        h('span', {class: 'muted', text: '┄ driven route, · places, ▪ props, brown: doors'}),
        (D.plan.trajectory || []).length ? h('span', {style: 'color:#c49a55', text: '━ ground-truth trajectory'}) : null]),
      h('p', {class: 'muted', text: 'World frame W (REP-103): x east to the right, y north up, metres. ' + nNodes + ' nodes, ' +
        D.edges.length + ' edges (' + wrongEdges + ' wrong), ' + score.false_matches.length + ' false closures.' +
        (map.unplaced ? ' Nodes without a ground-truth pose are drawn in a row under the plan.' : '')}),
      h('div', {class: 'layout'}, [
        // The map's column as wide as the map (the node buttons wrap), the panels beside it.
        h('div', {style: 'max-width:' + (map.width + 2) + 'px'}, [map.svg, h('p', {}, nodes.map((n, i) => nodeButton(i)))]),
        h('div', {id: 'panels'}, [h('p', {id: 'panel-hint', class: 'muted',
          text: 'Click a node on the map (or a node button) to see its images and ridge data.'})].concat(nodes.map(nodePanel)))])]);

    // Precision-recall, the tables, timing, the event log and the scenario.
    add(main, [h('h2', {text: 'Precision–recall'}),
      h('p', {class: 'muted', text: 'Each step is a query against the nodes older than the exclusion window; the threshold ' +
        'sweeps over the recorded similarities (' + score.queries_with_revisit + ' queries with a revisit).'}), prPlot()]);
    scoreTables(main);
    contactSheet(main);
    timingTable(main);
    eventLog(main);
    if (D.scenario_yaml) add(main, h('details', {}, [h('summary', {text: 'scenario.yaml'}), h('pre', {text: D.scenario_yaml})]));

    document.querySelectorAll('[data-show-node]').forEach((e) =>
      e.addEventListener('click', () => showNode(e.getAttribute('data-show-node'))));
    // Open a node's panel from the address: report.html#node-3 or report.html?node=3.
    const m = /^#node-([0-9]+)$/.exec(location.hash);
    const q = new URLSearchParams(location.search).get('node');
    if (m) showNode(m[1]);
    else if (q !== null && /^[0-9]+$/.test(q)) showNode(q);
  }

  build();
})();
