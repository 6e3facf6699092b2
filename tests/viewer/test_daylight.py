"""The viewer's time-of-day slider against prtkit's own sky and sun (prtkit.lighting.sky, sun): the page only
interpolates the precomputed tables (prtkit.viewer.daylight) and turns them, so its light must match a direct
projection of the Preetham sky at the NOAA sun position of that minute."""

from __future__ import annotations

import datetime as dt

import numpy as np
import pytest

from prtkit.errors import PrtkitError
from prtkit.lighting.sky import PreethamSky, sky_sh
from prtkit.lighting.sun import sun_direction, sun_irradiance, sun_position
from prtkit.viewer.daylight import daylight_tables, parse_daylight_option

START = dt.datetime(2026, 6, 21, tzinfo=dt.timezone.utc)
PLACE = dict(latitude=48.14, longitude=11.58, turbidity=3.0, albedo=0.2)


@pytest.fixture(scope="module")
def daylight_url(bunny, probes):
    from prtkit.viewer import build_payload, make_server

    _, prt, prtc = bunny
    day = daylight_tables(prt.order, START, **PLACE)
    srv = make_server(build_payload(prt, name="bunny.prt", probes=probes, compressed_form=prtc,
                                    show_progress=False, daylight=day))
    import threading

    threading.Thread(target=srv.serve_forever, kwargs={"poll_interval": 0.1}, daemon=True).start()
    yield f"http://127.0.0.1:{srv.server_address[1]}/"
    srv.shutdown()
    srv.server_close()


def _slide(minutes: int) -> dict:
    return {"eval": f"""
const v = window.prtViewer.viewer;
const s = document.getElementById('time'); s.value = '{minutes}'; s.dispatchEvent(new Event('input'));
const sun = document.getElementById('sun'); sun.checked = true; sun.dispatchEvent(new Event('change'));
v.renderOnce();
const p = v.sun.light.position, t = v.sun.light.target.position;
const r = v.readLinear(96, 72);
const a = new Float32Array(Uint8Array.from(atob(r.base64), c => c.charCodeAt(0)).buffer);
let sum = 0; for (let i = 0; i < a.length; i += 4) sum += a[i] + a[i + 1] + a[i + 2];
return {{light: Array.from(v.light), state: v.daylightState, sunDir: [p.x - t.x, p.y - t.y, p.z - t.z],
        sunOn: v.sun.light.visible, label: document.getElementById('timeValue').textContent,
        shown: document.getElementById('timeRow').style.display, sum}};"""}


def test_time_slider_matches_direct_projection(drive, daylight_url, page_errors):
    out = drive({"url": daylight_url, "width": 320, "height": 240, "steps": [_slide(600), _slide(1380)]})
    assert page_errors(out) == []
    noon, night = out["results"]
    assert noon["shown"] == "" and noon["label"].startswith("10:00 UTC")
    t = START + dt.timedelta(minutes=600)
    e, a = sun_position(t, PLACE["latitude"], PLACE["longitude"])
    E = sun_irradiance(e, 3.0)
    ref = sky_sh(PreethamSky(e, a, 3.0, 0.2, sun_irradiance=E), 3)
    got = np.array(noon["light"]).reshape(-1, 3)
    # tables: 1 degree of elevation, 10 minutes of sun path, float32; the page interpolates linearly
    assert np.linalg.norm(got - ref) / np.linalg.norm(ref) < 5e-3
    assert noon["state"]["elevation"] == pytest.approx(e, abs=0.05)
    d = np.array(noon["sunDir"]) / np.linalg.norm(noon["sunDir"])
    assert d @ sun_direction(e, a) > 0.9999 and noon["sunOn"]
    # 23:00 UTC in Munich in June: the sun is 15+ degrees below the horizon: no sky, no sun, a black picture
    assert not np.any(np.array(night["light"])) and not night["sunOn"] and night["sum"] == 0
    assert noon["sum"] > 0


@pytest.mark.parametrize("text, match", [("lat=10,lon=0", "time="), ("time=2026-06-21,lat=99", "latitude"),
                                         ("time=2026-06-21,sun=0", "set by the time")])
def test_bad_daylight_option(text, match):
    with pytest.raises(PrtkitError, match=match):
        parse_daylight_option(text)
