/* page.js - the player of a kick lesson page, inlined into the page.
 *
 * It reads the page's data block (<script id="kick-data">, JSON written by
 * src/io/page.c): a list of sources, each a picture sequence of the lesson
 * (the runs side by side, or one run's slide) with its frame count, its
 * frame clock (fps frames per second of playback; frame k shows the walker
 * at t = k / (fps * slowdown) s of simulated time), its videos when kick made
 * them, and its marks (heel strikes and falls at simulated times t). It plays
 * the video when the browser can, and the PNG frames otherwise, with the
 * same controls and keys either way.
 *
 * State lives on the player element as data attributes (data-frame,
 * data-frames, data-playing, data-rate, data-mode), which the browser tests
 * read; nothing here talks to the network.
 */
(function () {
  'use strict';
  var dataEl = document.getElementById('kick-data');
  var root = document.getElementById('player');
  if (!dataEl || !root) return;
  var data = JSON.parse(dataEl.textContent);
  var sources = data.sources || [];
  if (!sources.length) return;

  var SPEEDS = [0.25, 0.5, 0.75, 1, 1.25, 1.5, 2, 3, 4];
  var AHEAD = 48, BEHIND = 8; /* frames kept loaded around the current one */
  var screen = root.querySelector('.screen');
  var controls = root.querySelector('.controls');
  var q = function (sel) { return controls.querySelector(sel); };
  var playBtn = q('.play'), backBtn = q('.back'), fwdBtn = q('.fwd');
  var speedSel = q('.speed'), sourceSel = q('.source'), readout = q('.readout');
  var scrubber = q('.scrubber'), marksEl = q('.marks');

  var st = {
    src: null,      /* the source shown */
    mode: '',       /* 'video' or 'frames' */
    frame: 0,       /* the frame shown, 0-based */
    n: 1,           /* frames of the source */
    playing: false,
    rate: 1,        /* playback speed, one of SPEEDS */
    video: null,    /* the <video>, in video mode */
    img: null,      /* the <img>, in frames mode */
    cache: {},      /* frame -> Image, loaded or loading */
    raf: 0,         /* the animation frame callback's id while playing */
    t0: 0, f0: 0    /* frames mode: when (ms) playing started and from which frame */
  };

  function pad5(k) { var s = String(k); while (s.length < 5) s = '0' + s; return s; }
  function frameUrl(s, k) { return s.dir + 'frame_' + pad5(k + 1) + '.png'; }
  function frameDt(s) { return 1 / (s.fps * s.slowdown); }
  function clampFrame(k) { return Math.max(0, Math.min(st.n - 1, k)); }
  /* the first frame at or after simulated time t (a strike shows there) */
  function frameAt(t) { return clampFrame(Math.ceil(t / frameDt(st.src) - 1e-9)); }

  function fmt(x) { return (Math.round(x * 1000) / 1000).toFixed(3); }
  /* simulated time T (s) in the units of s.t_unit: t_size seconds each */
  function fmtT(s, t) { return fmt(t / (s.t_size || 1)); }

  function update() {
    var s = st.src, t = st.frame * frameDt(s);
    playBtn.textContent = st.playing ? 'Pause' : 'Play';
    playBtn.setAttribute('aria-pressed', st.playing ? 'true' : 'false');
    scrubber.max = String(st.n - 1);
    scrubber.value = String(st.frame);
    var unit = ' ' + (s.t_unit || 's'); /* sqrt(l/g) in a lesson labelled in scaled units */
    scrubber.setAttribute('aria-valuetext', 'frame ' + (st.frame + 1) + ' of ' + st.n + ', t = ' + fmtT(s, t) + unit);
    readout.textContent = 't = ' + fmtT(s, Math.min(t, s.t_end)) + unit + (t > s.t_end + 1e-9 ? ' (end)' : '')
      + ' · frame ' + (st.frame + 1) + '/' + st.n + ' · ' + st.rate + '×';
    root.dataset.frame = String(st.frame);
    root.dataset.frames = String(st.n);
    root.dataset.playing = st.playing ? '1' : '0';
    root.dataset.rate = String(st.rate);
    root.dataset.mode = st.mode;
  }

  /* frames mode: make sure the frames around k are loading, drop the rest */
  function preload(k) {
    var keep = {};
    for (var i = Math.max(0, k - BEHIND); i <= Math.min(st.n - 1, k + AHEAD); i++) {
      keep[i] = true;
      if (!st.cache[i]) {
        var im = new Image();
        im.decoding = 'async';
        im.src = frameUrl(st.src, i);
        st.cache[i] = im;
      }
    }
    for (var key in st.cache)
      if (!keep[key]) delete st.cache[key];
  }

  function show(k) {
    st.frame = clampFrame(k);
    if (st.mode === 'video') {
      var v = st.video;
      if (!st.playing && v.readyState >= 1)
        v.currentTime = (st.frame + 0.5) / st.src.fps; /* the middle of the frame's time */
    } else {
      var url = frameUrl(st.src, st.frame);
      preload(st.frame);
      var im = st.cache[st.frame];
      if (im && im.complete && im.naturalWidth) {
        st.img.src = url;
      } else {
        var want = st.frame;
        im.addEventListener('load', function () {
          if (st.frame === want && st.mode === 'frames') st.img.src = url;
        }, { once: true });
      }
    }
    update();
  }

  function tick(now) {
    if (!st.playing) return;
    if (st.mode === 'video') {
      var v = st.video;
      st.frame = clampFrame(Math.floor(v.currentTime * st.src.fps));
      if (v.ended) { st.playing = false; st.frame = st.n - 1; }
      update();
    } else {
      var target = st.f0 + Math.floor((now - st.t0) / 1000 * st.src.fps * st.rate);
      if (target >= st.n - 1) {
        st.playing = false;
        show(st.n - 1);
        return;
      }
      if (target !== st.frame) show(target);
    }
    if (st.playing) st.raf = requestAnimationFrame(tick);
  }

  function play() {
    if (st.playing) return;
    if (st.frame >= st.n - 1) show(0); /* as players do: play at the end starts over */
    st.playing = true;
    if (st.mode === 'video') {
      st.video.playbackRate = st.rate;
      var p = st.video.play();
      if (p && p.catch) p.catch(function () { st.playing = false; update(); });
    } else {
      st.t0 = performance.now();
      st.f0 = st.frame;
    }
    update();
    st.raf = requestAnimationFrame(tick);
  }

  function pause() {
    if (!st.playing) return;
    st.playing = false;
    cancelAnimationFrame(st.raf);
    if (st.mode === 'video') {
      st.video.pause();
      st.frame = clampFrame(Math.floor(st.video.currentTime * st.src.fps));
    }
    update();
  }

  function toggle() { if (st.playing) pause(); else play(); }
  function go(k) { pause(); show(k); }
  function step(d) { go(st.frame + d); }

  function setRate(r) {
    st.rate = r;
    speedSel.value = String(r);
    if (st.mode === 'video') {
      st.video.playbackRate = r;
    } else if (st.playing) {
      st.t0 = performance.now();
      st.f0 = st.frame;
    }
    update();
  }
  function speedStep(d) {
    var i = SPEEDS.indexOf(st.rate);
    if (i < 0) i = SPEEDS.indexOf(1);
    setRate(SPEEDS[Math.max(0, Math.min(SPEEDS.length - 1, i + d))]);
  }

  /* the next (d = 1) or previous (d = -1) mark's frame from the current one */
  function markStep(d) {
    var frames = st.src.marks.map(function (m) { return frameAt(m.t); });
    frames.sort(function (a, b) { return a - b; });
    var k = st.frame;
    if (d > 0) {
      for (var i = 0; i < frames.length; i++) if (frames[i] > k) return go(frames[i]);
      return go(st.n - 1);
    }
    for (var j = frames.length - 1; j >= 0; j--) if (frames[j] < k) return go(frames[j]);
    return go(0);
  }

  function drawMarks() {
    marksEl.textContent = '';
    var s = st.src, last = Math.max(1, st.n - 1);
    s.marks.forEach(function (m) {
      var b = document.createElement('button');
      var pos = Math.min(st.n - 1, m.t / frameDt(s));
      b.type = 'button';
      b.className = 'mark ' + (m.kind === 'fall' ? 'fall' : 'strike');
      b.style.left = (100 * pos / last) + '%';
      b.dataset.t = String(m.t);
      b.dataset.run = m.run;
      var what = m.kind === 'fall' ? 'fell' : 'heel strike ' + m.step;
      b.title = m.run + ': ' + what + ' at t = ' + fmtT(s, m.t) + ' ' + (s.t_unit || 's') + (m.text ? ' (' + m.text + ')' : '');
      b.setAttribute('aria-label', b.title);
      b.tabIndex = -1; /* the keys [ and ] reach them */
      b.addEventListener('click', function () { go(frameAt(m.t)); });
      marksEl.appendChild(b);
    });
  }

  function useFrames(s) {
    st.mode = 'frames';
    st.n = Math.max(1, s.frames);
    var img = document.createElement('img');
    img.alt = s.alt;
    img.className = 'frame';
    img.src = frameUrl(s, 0);
    screen.textContent = '';
    screen.appendChild(img);
    st.img = img;
    st.video = null;
  }

  function useVideo(s) {
    st.mode = 'video';
    st.n = Math.max(1, s.frames);
    var v = document.createElement('video');
    v.muted = true;
    v.playsInline = true;
    v.preload = 'auto';
    v.setAttribute('aria-label', s.alt);
    if (s.poster) v.poster = s.poster;
    s.videos.forEach(function (f, i) {
      var so = document.createElement('source');
      so.src = f.src;
      so.type = f.type;
      if (i === s.videos.length - 1) {
        /* every source failed: the PNG frames, when there are any */
        so.addEventListener('error', function () {
          if (st.video !== v) return;
          if (s.frames > 0) { pause(); useFrames(s); drawMarks(); show(0); }
          else root.dataset.mode = 'none';
        });
      }
      v.appendChild(so);
    });
    v.addEventListener('loadedmetadata', function () {
      if (!s.frames && isFinite(v.duration)) st.n = Math.max(1, Math.round(v.duration * s.fps));
      drawMarks();
      show(st.frame);
    });
    v.addEventListener('ended', function () { st.playing = false; st.frame = st.n - 1; update(); });
    screen.textContent = '';
    screen.appendChild(v);
    st.video = v;
    st.img = null;
  }

  function choose(i) {
    pause();
    var s = sources[i];
    st.src = s;
    st.cache = {};
    st.frame = 0;
    if (s.videos && s.videos.length) useVideo(s); else useFrames(s);
    drawMarks();
    show(0);
  }

  /* a click leaves the focus where it was, so Space still plays afterwards
   * instead of pressing the button clicked last (Tab still reaches them) */
  controls.addEventListener('mousedown', function (e) {
    if (e.target.closest('button')) e.preventDefault();
  });
  playBtn.addEventListener('click', toggle);
  backBtn.addEventListener('click', function () { step(-1); });
  fwdBtn.addEventListener('click', function () { step(1); });
  /* a menu gives the keys back to the player once a choice is made */
  speedSel.addEventListener('change', function () { setRate(Number(speedSel.value)); speedSel.blur(); });
  scrubber.addEventListener('input', function () { go(Number(scrubber.value)); });
  if (sources.length > 1) {
    sources.forEach(function (s, i) {
      var o = document.createElement('option');
      o.value = String(i);
      o.textContent = s.label;
      sourceSel.appendChild(o);
    });
    sourceSel.addEventListener('change', function () { choose(Number(sourceSel.value)); sourceSel.blur(); });
    sourceSel.parentNode.hidden = false;
  }

  document.addEventListener('keydown', function (e) {
    if (e.ctrlKey || e.metaKey || e.altKey) return;
    var t = e.target, tag = t && t.tagName;
    if (tag === 'SELECT' || tag === 'TEXTAREA' || (tag === 'INPUT' && t !== scrubber)) return;
    if ((tag === 'BUTTON' || tag === 'A' || tag === 'SUMMARY') && (e.key === ' ' || e.key === 'Enter')) return;
    var fps = st.src.fps;
    switch (e.key) {
    case ' ': case 'k': case 'K': toggle(); break;
    case 'ArrowLeft': case ',': step(-1); break;
    case 'ArrowRight': case '.': step(1); break;
    case 'j': case 'J': go(st.frame - Math.round(fps)); break;
    case 'l': case 'L': go(st.frame + Math.round(fps)); break;
    case '<': speedStep(-1); break;
    case '>': speedStep(1); break;
    case 'Home': go(0); break;
    case 'End': go(st.n - 1); break;
    case '[': markStep(-1); break;
    case ']': markStep(1); break;
    default:
      if (e.key.length === 1 && e.key >= '0' && e.key <= '9') {
        go(Math.round(Number(e.key) / 10 * (st.n - 1))); /* as players do: 3 is 30 % */
        break;
      }
      return;
    }
    e.preventDefault();
  });

  controls.hidden = false;
  choose(0);
}());
