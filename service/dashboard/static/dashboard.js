// truck-atc dashboard: the live parts. Pages are complete without this script; it only keeps them current.
"use strict";

(function () {
  function text(id, value) {
    var el = document.getElementById(id);
    if (el) el.textContent = value;
  }

  function num(value, digits) {
    if (value === null || value === undefined) return "\u2014";
    if (typeof value !== "number") return String(value);
    if (Number.isInteger(value)) return String(value);
    return Number(value.toPrecision(digits || 4)).toString();
  }

  // Job list: while a listed job is queued or running, refresh the rows every 2 s.
  function followList(table) {
    var url = table.getAttribute("data-fragment-url");
    function tick() {
      var body = document.getElementById("job-rows");
      if (!body || body.getAttribute("data-active") !== "true") return;
      fetch(url, { credentials: "same-origin", headers: { Accept: "text/html" } })
        .then(function (r) { return r.ok ? r.text() : Promise.reject(r.status); })
        .then(function (html) {
          var holder = document.createElement("table");
          holder.innerHTML = html;
          var fresh = holder.querySelector("tbody");
          var old = document.getElementById("job-rows");
          if (fresh && old) {
            // keep the jobs ticked for comparison across the refresh
            old.querySelectorAll("input[name=job]:checked").forEach(function (box) {
              var same = fresh.querySelector("input[name=job][value='" + box.value + "']");
              if (same) same.checked = true;
            });
            var focused = document.activeElement && document.activeElement.id;
            old.replaceWith(fresh);
            if (focused && old.contains(document.activeElement) === false) {
              var again = document.getElementById(focused);
              if (again) again.focus();
            }
          }
        })
        .catch(function () {})
        .finally(function () { setTimeout(tick, 2000); });
    }
    setTimeout(tick, 2000);
  }

  // Job detail: follow the SSE stream; redraw the charts at most once a second; reload when finished.
  function followJob(section) {
    var chartsUrl = section.getAttribute("data-convergence-url");
    var chartsDue = false, chartsBusy = false;
    function refreshCharts() {
      if (chartsBusy) { chartsDue = true; return; }
      chartsBusy = true; chartsDue = false;
      fetch(chartsUrl, { credentials: "same-origin" })
        .then(function (r) { return r.ok ? r.text() : Promise.reject(r.status); })
        .then(function (html) { document.getElementById("convergence").innerHTML = html; })
        .catch(function () {})
        .finally(function () {
          setTimeout(function () { chartsBusy = false; if (chartsDue) refreshCharts(); }, 1000);
        });
    }
    var source = new EventSource(section.getAttribute("data-events-url"));
    text("live-note", "Following the job live.");
    source.addEventListener("progress", function (e) {
      var event = JSON.parse(e.data), p = event.data || {};
      text("p-iteration", num(p.iteration));
      text("p-element", p.element || "\u2014");
      text("p-evaluations", num(p.evaluations));
      text("p-best-objective", num(p.best_objective));
      text("p-inconsistency", num(p.inconsistency, 3));
      text("p-cache-hit-rate", num(p.cache_hit_rate, 3));
      text("p-message", p.message || "\u2014");
      if (typeof p.elapsed_s === "number") text("job-elapsed", p.elapsed_s.toFixed(1) + " s");
      refreshCharts();
    });
    source.addEventListener("state", function (e) {
      var state = (JSON.parse(e.data).data || {}).state;
      var badge = document.getElementById("job-state");
      if (state && badge) {
        badge.textContent = state;
        badge.className = "state state-" + state;
        badge.setAttribute("data-state", state);
      }
    });
    source.addEventListener("end", function () {
      source.close();
      window.location.reload();
    });
  }

  document.addEventListener("DOMContentLoaded", function () {
    var table = document.querySelector("[data-live-list]");
    if (table) followList(table);
    var job = document.querySelector("[data-job-live]");
    if (job && window.EventSource) followJob(job);
    var sweep = document.querySelector("[data-refresh-s]");
    if (sweep) {
      setTimeout(function () { window.location.reload(); },
                 1000 * Number(sweep.getAttribute("data-refresh-s")));
    }
  });
})();
