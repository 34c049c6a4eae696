"""ISO 10819 values under grip force and vibration level (analytics.grip) and its figure."""

from __future__ import annotations

import numpy as np
import pytest

from analytics.grip import (
    H_BANDS,
    M_BANDS,
    band_nodes,
    band_rms,
    contact_margin,
    grip_study,
    iso_at_level,
    loss_of_contact,
)
from analytics.hbm import frequency_response
from analytics.static import preload
from havmj import figures
from havmj.hand_arm import glove_stiffening, model


def linear_tr(mech, q):
    f, w = band_nodes(q)
    H = frequency_response(mech, f)
    b = band_rms(np.abs(H.role("palm_tissue") / H.role("handle")), w)
    return b[M_BANDS].mean(), b[H_BANDS].mean()


def test_band_values_of_the_linear_models():
    """The stand-in band helper reproduces READINGS.md's independent lab reference for the paper's
    linear models (Table 1's glove TR_M 0.97, TR_H 0.64; the paper's optimum 0.77, 0.30), and six
    nodes per band are converged (against twelve)."""
    assert M_BANDS.sum() == 10 and H_BANDS.sum() == 9 and (M_BANDS & H_BANDS).sum() == 1
    for params, ref in (("table1", (0.97, 0.64)), ("paper-optimum", (0.77, 0.30))):
        six, twelve = linear_tr(model("gloved", params), 6), linear_tr(model("gloved", params), 12)
        np.testing.assert_allclose(six, ref, atol=0.006)
        np.testing.assert_allclose(six, twelve, rtol=1e-8)


@pytest.fixture(scope="module")
def preloaded():
    return preload(glove_stiffening(model("gloved", "paper-optimum")), 30.0, 50.0)


def test_small_level_is_the_tangent_model(preloaded):
    """At a small handle level the nonlinear band values are the tangent model's, and the contact
    margin is the static compression minus the linear dynamic force amplitude."""
    r = iso_at_level(preloaded.mechanism, model("bare"), 1e-3, nodes_per_band=2)
    m, h = linear_tr(preloaded.tangent, 2)
    assert r.tr_m == pytest.approx(m, rel=1e-9) and r.tr_h == pytest.approx(h, rel=1e-9)
    assert not r.contact_lost and r.contacts == ("k6", "k7")
    static = np.array([preloaded.contact_force[c] for c in r.contacts])
    f = r.freq_hz
    H = frequency_response(preloaded.tangent, f)
    mech = preloaded.mechanism
    amp = 1e-3 / (2 * np.pi * f) ** 2 / np.abs(H.role("handle"))
    for c_i, (a, b) in enumerate((("zH", "ztf"), ("ztp", "zH"))):
        link = preloaded.tangent.link(r.contacts[c_i])
        dyn = np.abs((link.stiffness + 2j * np.pi * f * link.damping) * (H.dof(a) - H.dof(b))) * amp
        np.testing.assert_allclose(r.margin[:, c_i], static[c_i] - dyn, rtol=1e-7)
    assert contact_margin(r.response)[0].shape == (f.size, 2)
    assert mech.dof_of("handle") == "zH"


def test_loss_of_contact_is_where_the_margin_reaches_zero(preloaded):
    loss = loss_of_contact(preloaded.mechanism, nodes_per_band=2, candidates=2)
    assert loss.link == "k6" and 10 < loss.level < 60
    assert loss.level == pytest.approx(loss.linear_estimate, rel=0.2)
    from analytics.mhb import Target, multi_harmonic_balance

    def margin(level):
        A = level / (2 * np.pi * loss.freq_hz) ** 2
        r = multi_harmonic_balance(preloaded.mechanism, [loss.freq_hz], 1e-3, 5, target=Target("zH", A))
        return contact_margin(r)[0].min()

    assert margin(loss.level * 1.001) < 0 < margin(loss.level * 0.999)


def test_grip_stiffens_the_glove_and_the_figure(tmp_path, assert_real_png):
    """More grip, more compressed (stiffer) material, less isolation: TR_M and TR_H of the paper's
    optimum rise with grip, above its linear values; contact is lost exactly at the levels at and
    above the loss level. The figure renders."""
    s = grip_study(gloves=("paper-optimum",), grips=(15.0, 80.0), levels=(1.0, 30.0), nodes_per_band=2)
    assert s.tr_m.shape == (1, 2, 2) and s.bands.shape == (1, 2, 2, 18)
    assert s.linear_tr_m[0] < s.tr_m[0, 0, 0] < s.tr_m[0, 1, 0]
    assert s.linear_tr_h[0] < s.tr_h[0, 0, 0] < s.tr_h[0, 1, 0]
    for i in range(2):
        np.testing.assert_array_equal(s.contact_lost[0, i], s.levels >= s.loss[0][i].level)
    assert s.loss[0][1].level > s.loss[0][0].level
    d = s.to_dict()
    assert "ILLUSTRATIVE" in d["estimate"] and d["paper-optimum"]["loss_of_contact"][0]["link"] == "k6"
    assert "TR_M / TR_H" in s.table()
    fig = figures.plot_grip_study(s)
    assert len(fig.axes) == 4
    (png,) = figures.save(fig, tmp_path, "grip_study", formats=("png",))
    assert_real_png(png)
