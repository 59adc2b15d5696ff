// Internal to explain/: the report's inline style sheet and script.
//
// The script plays the trap: the buttons previous / next / play step through the
// <li class="step"> items; the current step's data-key marks the map element(s) with the
// same data-key, and its data-node the graph node, with the class "current". When the page
// is opened with #selftest, it clicks "next" once and writes what it observed into
// <pre id="selftest"> as JSON (for the headless-browser test). Choosing a suggestion of
// "How to fix it" (<li class="fix" data-keys="[...]">) marks the map elements with those
// keys "restricted"; the first is chosen on load, the self-test also chooses the last.
#pragma once

namespace gr1x::html {

inline constexpr const char* kStyle = R"css(
body { font-family: system-ui, sans-serif; margin: 1em 2em; color: #222; background: #fafafa; }
h1 { font-size: 1.4em; margin-bottom: 0; } h2 { font-size: 1.15em; } h3 { font-size: 1em; }
.file { color: #666; margin-top: 0.2em; }
section { margin: 0.5em 0 1.5em; }
.columns { display: flex; flex-wrap: wrap; gap: 2em; align-items: flex-start; }
.summary { font-weight: bold; }
.note { color: #666; font-size: 0.9em; }
svg { background: #fff; border: 1px solid #ccc; max-width: 100%; height: auto; }
.region { stroke: #333; stroke-width: 1; fill-opacity: 0.75; }
.region.trap { stroke: #e07000; stroke-width: 4; stroke-dasharray: 8 4; }
.region.current, tr.current { background: #ffd0d0; }
.state.current { stroke: #d00000; stroke-width: 6; stroke-dasharray: none; fill-opacity: 1; }
.rname { font-size: 14px; text-anchor: middle; dominant-baseline: middle; pointer-events: none; }
.region.piece { stroke: none; }
.region.piece.trap { stroke: #e07000; stroke-width: 3; stroke-dasharray: 6 3; }
.rname.locative { font-size: 12px; font-style: italic; }
.outline { fill: none; stroke: #333; stroke-width: 1.5; pointer-events: none; }
.outline.locative { stroke: #5050c0; stroke-width: 2; stroke-dasharray: 6 3; }
.obstacle { fill: #666; fill-opacity: 0.6; stroke: #333; }
.cycle-path { fill: none; stroke: #e07000; stroke-width: 3; marker-end: url(#arrow); opacity: 0.8; }
.callout { font-size: 13px; fill: #d00000; font-weight: bold; text-anchor: middle; pointer-events: none; }
.state { fill: #9bb7d4; stroke: #335; stroke-width: 1; }
.state.trap { fill: #ffb866; }
.edge { stroke: #999; stroke-width: 1; marker-end: url(#arrowsmall); }
.node { fill: #cfe0f3; stroke: #335; stroke-width: 1; }
.node.cycle { fill: #ffd9a8; } .node.trap { fill: #ff9f40; }
.node.deadlock { fill: #f08080; stroke: #900; stroke-width: 2; }
.node.initial { stroke-width: 3; }
.node.current { stroke: #d00000; stroke-width: 4; }
.nlabel { font-size: 9px; text-anchor: middle; fill: #444; pointer-events: none; }
.group { fill: #f4f4f4; stroke: #bbb; } .gtitle { font-size: 12px; }
.line { font-family: ui-monospace, monospace; padding: 1px 6px; white-space: pre-wrap; }
.line .ln { display: inline-block; width: 2.5em; color: #888; }
.line .tag { margin-left: 1em; font-family: system-ui, sans-serif; font-size: 0.8em; color: #555; }
.line.core { background: #ffb3b3; font-weight: bold; }
.line.goal { background: #fff0a0; font-weight: bold; }
.line.context { background: #d8ecff; }
.line.assumption { background: #eee; }
.line.uninvolved { color: #777; }
.legend .line { margin-right: 0.5em; }
.controls button { font-size: 1em; padding: 0.3em 0.8em; }
#steps { padding-left: 1.2em; min-width: 22em; } .where { font-weight: bold; color: #d00000; }
.vals { font-family: ui-monospace, monospace; }
.region.restricted, .region.piece.restricted { stroke: #1a7f37; stroke-width: 5; stroke-dasharray: none; }
.state.restricted { stroke: #1a7f37; stroke-width: 5; } tr.restricted { outline: 3px solid #1a7f37; }
#fix-list .fix { margin: 0.4em 0; } #fix-list .fix.chosen { background: #e6f4ea; }
#fix-list .edit, #fix-list .cost, #fix-list .acts { margin-left: 1.6em; font-size: 0.92em; }
table.summary-table { border-collapse: collapse; } .summary-table td, .summary-table th { border: 1px solid #ccc; padding: 2px 8px; }
)css";

inline constexpr const char* kScript = R"js(
(function () {
  'use strict';
  var steps = Array.prototype.slice.call(document.querySelectorAll('#steps .step'));
  var current = 0, timer = null;
  function each(selector, f) { Array.prototype.forEach.call(document.querySelectorAll(selector), f); }
  function highlighted() {
    var e = document.querySelector('#map .current');
    return e ? e.getAttribute('data-key') : null;
  }
  function placeCallout(step) {
    var callout = document.getElementById('callout');
    if (!callout) return;
    var anchor = document.querySelector('#map .current');
    if (!anchor || !anchor.hasAttribute('data-cx')) { callout.textContent = ''; return; }
    callout.setAttribute('x', anchor.getAttribute('data-cx'));
    callout.setAttribute('y', String(Number(anchor.getAttribute('data-cy')) + 20));
    callout.textContent = step.getAttribute('data-callout') || '';
  }
  function show(k) {
    if (steps.length === 0) return;
    current = (k % steps.length + steps.length) % steps.length;
    steps.forEach(function (s, i) { s.hidden = i !== current; });
    each('.current', function (e) { e.classList.remove('current'); });
    var step = steps[current];
    var key = step.getAttribute('data-key'), node = step.getAttribute('data-node');
    each('#map [data-key]', function (e) { if (e.getAttribute('data-key') === key) e.classList.add('current'); });
    if (node) each('#graph [data-node]', function (e) {
      if (e.getAttribute('data-node') === node) e.classList.add('current');
    });
    var counter = document.getElementById('counter');
    if (counter) counter.textContent = 'step ' + (current + 1) + ' of ' + steps.length;
    placeCallout(step);
  }
  function bind(id, f) { var b = document.getElementById(id); if (b) b.addEventListener('click', f); }
  bind('prev', function () { show(current - 1); });
  bind('next', function () { show(current + 1); });
  bind('play', function () {
    var b = document.getElementById('play');
    if (timer) { clearInterval(timer); timer = null; b.textContent = 'play'; return; }
    timer = setInterval(function () { show(current + 1); }, 1000);
    b.textContent = 'pause';
  });
  function showFix(li) {
    var keys = JSON.parse(li.getAttribute('data-keys') || '[]');
    each('#map [data-key]', function (e) {
      e.classList.toggle('restricted', keys.indexOf(e.getAttribute('data-key')) >= 0);
    });
    each('#fix-list .fix', function (f) { f.classList.toggle('chosen', f === li); });
  }
  var fixes = Array.prototype.slice.call(document.querySelectorAll('#fix-list .fix'));
  fixes.forEach(function (li) {
    var radio = li.querySelector('input');
    if (radio) radio.addEventListener('change', function () { showFix(li); });
  });
  function restricted() { return document.querySelectorAll('#map .restricted').length; }
  show(0);
  if (fixes.length > 0) showFix(fixes[0]);
  if (location.hash === '#selftest') {
    var restrictedFirst = restricted();
    if (fixes.length > 1) fixes[fixes.length - 1].querySelector('input').click();
    var before = highlighted(), next = document.getElementById('next');
    if (next) next.click();
    var report = {
      steps: steps.length,
      step_after: current + 1,
      before: before,
      after: highlighted(),
      map: !!document.getElementById('map'),
      regions: document.querySelectorAll('#map .region').length,
      core_lines: document.querySelectorAll('#spec-core .line.core').length,
      goal_lines: document.querySelectorAll('#spec-core .line.goal').length,
      buttons: ['prev', 'next', 'play'].filter(function (id) { return !!document.getElementById(id); }).length,
      fixes: fixes.length,
      restricted_first: restrictedFirst,
      restricted_last: restricted()
    };
    if (timer) clearInterval(timer);
    var pre = document.getElementById('selftest');
    pre.textContent = JSON.stringify(report);
    pre.hidden = false;
  }
})();
)js";

}  // namespace gr1x::html
