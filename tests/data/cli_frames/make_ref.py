#!/usr/bin/env python3
"""Write tests/data/cli_frames/ref.txt: reference values for tests/test_cli_frames.sh.

Usage (from the repository root):
    python3 tests/data/cli_frames/make_ref.py > tests/data/cli_frames/ref.txt
Needs: pyerfa, numpy, jplephem, de421 (pip install pyerfa numpy jplephem de421).

For each `frames` case (a UTC MJD, optional dUT1, xp, yp, r/v and a site):
  tai_minus_utc_s   eraDat on the UTC calendar day
  tt_minus_utc_s    (eraUtctai, eraTaitt) TT - UTC
  leap_table_expired 1 when the UTC day is on or after MJD 61222 (the
                    documented end of nadir's leap-second table, time.h)
  era_rad           eraEra00 of UT1 = eraUtcut1(UTC, dUT1)
  icrf_to_geoc      eraC2t06a(TT, UT1, xp, yp): the full IAU 2006/2000A chain
  icrf_to_selc      the IAU/WGCCRE Moon model (Archinal et al. 2011, Celest.
                    Mech. Dyn. Astr. 109, 101, Table 2), evaluated here in numpy
                    as R3(W) R1(90 deg - delta0) R3(90 deg + alpha0), d in TT days
  moon_icrf_m       DE421 geocentric Moon, TT taken as TDB
  sun_icrf_m        DE421 Sun - Earth, Earth = EMB - Moon / (1 + EMRAT), TT as TDB
  icrf_to_lvlh      rows X, Y, Z of docs/conventions.md §4: Z = -r/|r|,
                    Y = Z x v/|Z x v|, X = Y x Z (numpy)
  icrf_to_topo      rows east, north, up of the WGS84 normal at (lat, lon)
                    (docs/conventions.md §4) times eraC2t06a
  site_icrf_m       eraC2t06a^T eraGd2gc(WGS84, lon, lat, h)
For each `geodetic` case: eraGd2gc(WGS84, lon, lat, h).
"""
import importlib.metadata
import warnings
from fractions import Fraction

import de421
import erfa
import erfa.version
import jplephem
import numpy as np
from jplephem.ephem import Ephemeris

DJM0 = 2400000.5
LEAP_VALID_UNTIL_MJD = 61222   # nadir/time.h NADIR_TIME_LEAP_VALID_UNTIL_MJD

# name, mjd_utc, dut1_s, xp_rad, yp_rad, r_icrf_m, v_icrf_m_s, site (lat, lon, h)
CASES = [
    ("j2000", 51544.5, None, None, None, None, None, None),
    # inside the leap second 2016-12-31 23:59:60.5 (day of 86401 s)
    ("leap", 57753.0 + 86400.5 / 86401.0, -0.4, None, None, None, None,
     (-0.6, 2.5, -30.0)),
    ("eop", 60841.3, 0.0123, 1.0e-6, 1.9e-6,
     (6778137.0, -1200000.5, 350000.25), (1200.0, 5100.0, 5250.0),
     (0.9, -1.3, 400.0)),
    # past the leap-second table: TAI-UTC taken as 37 s by both
    ("expired", 62502.75, -0.25, -8.0e-7, 2.2e-6,
     (-30000000.0, 28000000.0, 1000000.0), (-2200.0, -2100.0, 300.0),
     (1.2, 0.1, 2500.0)),
]

GEO = [
    ("mid", 0.6, -2.0, 500.0),
    ("equator", 0.0, 0.3, 0.0),
    ("south", -1.1, 3.0, -400.0),
    ("nearpole", 1.5707, -0.5, 12000.0),
    ("geo", 0.01, 1.9, 35786000.0),
]


def fmt(x):
    return repr(float(x))


def vec(key, xs):
    return key + " = " + " ".join(fmt(x) for x in np.ravel(xs))


def r1(a):
    c, s = np.cos(a), np.sin(a)
    return np.array([[1.0, 0.0, 0.0], [0.0, c, s], [0.0, -s, c]])


def r3(a):
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, s, 0.0], [-s, c, 0.0], [0.0, 0.0, 1.0]])


def moon_icrf_to_selc(dd):
    """Archinal et al. 2011, Table 2: alpha0, delta0, W (deg); dd = TT days
    from J2000 as an exact Fraction (the secular part of W, ~1e5 deg, is
    reduced modulo 360 exactly so that the reference adds no rounding)."""
    d = float(dd)
    T = d / 36525.0
    E = np.radians([
        125.045 - 0.0529921 * d, 250.089 - 0.1059842 * d,
        260.008 + 13.0120009 * d, 176.625 + 13.3407154 * d,
        357.529 + 0.9856003 * d, 311.589 + 26.4057084 * d,
        134.963 + 13.0649930 * d, 276.617 + 0.3287146 * d,
        34.226 + 1.7484877 * d, 15.134 - 0.1589763 * d,
        119.743 + 0.0036096 * d, 239.961 + 0.1643573 * d,
        25.053 + 12.9590088 * d])
    s, c = np.sin(E), np.cos(E)
    a0 = (269.9949 + 0.0031 * T - 3.8787 * s[0] - 0.1204 * s[1] + 0.0700 * s[2]
          - 0.0172 * s[3] + 0.0072 * s[5] - 0.0052 * s[9] + 0.0043 * s[12])
    d0 = (66.5392 + 0.0130 * T + 1.5419 * c[0] + 0.0239 * c[1] - 0.0278 * c[2]
          + 0.0068 * c[3] - 0.0029 * c[5] + 0.0009 * c[6] + 0.0008 * c[9]
          - 0.0009 * c[12])
    w0 = (Fraction("38.3213") + Fraction("13.17635815") * dd
          - Fraction("1.4e-12") * dd * dd) % 360
    w = (float(w0) + 3.5610 * s[0]
         + 0.1208 * s[1] - 0.0642 * s[2] + 0.0158 * s[3] + 0.0252 * s[4]
         - 0.0066 * s[5] - 0.0047 * s[6] - 0.0046 * s[7] + 0.0028 * s[8]
         + 0.0052 * s[9] + 0.0040 * s[10] + 0.0019 * s[11] - 0.0044 * s[12])
    return r3(np.radians(w)) @ r1(np.radians(90.0 - d0)) @ r3(np.radians(90.0 + a0))


def lvlh(r, v):
    r, v = np.asarray(r), np.asarray(v)
    z = -r / np.linalg.norm(r)
    y = np.cross(z, v)
    y /= np.linalg.norm(y)
    x = np.cross(y, z)
    return np.array([x, y, z])


def enu(lat, lon):
    sl, cl, so, co = np.sin(lat), np.cos(lat), np.sin(lon), np.cos(lon)
    return np.array([[-so, co, 0.0],
                     [-sl * co, -sl * so, cl],
                     [cl * co, cl * so, sl]])


def main():
    warnings.simplefilter("ignore")       # eraDat "dubious year" past 2028
    eph = Ephemeris(de421)
    print("# Reference values for tests/test_cli_frames.sh (nadir frames, nadir geodetic).")
    print("# Source: ERFA %s via pyerfa %s (IAU SOFA algorithms); JPL DE421 (de421 %s) via"
          % (erfa.version.erfa_version, erfa.__version__, importlib.metadata.version("de421")))
    print("# jplephem %s; numpy %s (LVLH, TOPO, IAU Moon model of Archinal et al. 2011)."
          % (jplephem.__version__, np.__version__))
    print("# Made by: python3 tests/data/cli_frames/make_ref.py > tests/data/cli_frames/ref.txt")
    print("# Blocks: 'case NAME' (then 'args ...' for nadir frames and its expected"
          " key = values lines), 'geo NAME' (lat lon h, then itrs_m), each ended by 'end'.")
    for name, mjd, dut1, xp, yp, r, v, site in CASES:
        args = ["--mjd-utc", fmt(mjd)]
        if dut1 is not None:
            args += ["--dut1-s", fmt(dut1)]
        if xp is not None:
            args += ["--xp-rad", fmt(xp), "--yp-rad", fmt(yp)]
        if r is not None:
            args += ["--r-icrf-m"] + [fmt(x) for x in r]
            args += ["--v-icrf-m-s"] + [fmt(x) for x in v]
        if site is not None:
            args += ["--site"] + [fmt(x) for x in site]
        dut1 = dut1 or 0.0
        xp = xp or 0.0
        yp = yp or 0.0
        iy, im, iday, fd = erfa.jd2cal(DJM0, mjd)
        dat = erfa.dat(iy, im, iday, fd)
        # UTC to ERFA as whole day + exact fraction: no resolution lost.
        day = np.floor(mjd)
        tai1, tai2 = erfa.utctai(DJM0 + day, mjd - day)
        tt1, tt2 = erfa.taitt(tai1, tai2)
        ut11, ut12 = erfa.utcut1(DJM0 + day, mjd - day, dut1)
        # TT - UTC from ERFA's own scales: UTC seconds of the day counted
        # with the day's length (86401 s before a leap second).
        iy2, im2, id2, _ = erfa.jd2cal(DJM0, day + 1.0)
        day_len = 86400.0 + erfa.dat(iy2, im2, id2, 0.0) - erfa.dat(iy, im, iday, 0.0)
        tt_utc = ((tt1 - DJM0) + tt2 - day) * 86400.0 - (mjd - day) * day_len
        c2t = erfa.c2t06a(tt1, tt2, ut11, ut12, xp, yp)
        d = Fraction(tt1 - 2451545.0) + Fraction(tt2)
        # Geocentric Moon; Earth = EMB - Moon / (1 + EMRAT); Sun - Earth.
        moon = eph.position("moon", tt1 + tt2)
        earth = eph.position("earthmoon", tt1 + tt2) - moon / (1.0 + eph.EMRAT)
        sun = (eph.position("sun", tt1 + tt2) - earth) * 1e3
        moon = moon * 1e3
        print("case " + name)
        print("args " + " ".join(args))
        print(vec("tai_minus_utc_s", [dat]))
        # TT - UTC is exactly dat + 32.184 s; the day arithmetic above
        # (MJD ~ 6e4 in one double) confirms it to ~1e-5 s.
        assert abs(tt_utc - (dat + 32.184)) < 1e-4, (name, tt_utc)
        print(vec("tt_minus_utc_s", [dat + 32.184]))
        print("leap_table_expired = %d" % (1 if int(np.floor(mjd)) >= LEAP_VALID_UNTIL_MJD else 0))
        print(vec("era_rad", [erfa.era00(ut11, ut12)]))
        print(vec("icrf_to_geoc", c2t))
        print(vec("icrf_to_selc", moon_icrf_to_selc(d)))
        print(vec("moon_icrf_m", moon))
        print(vec("sun_icrf_m", sun))
        if r is not None:
            print(vec("icrf_to_lvlh", lvlh(r, v)))
        if site is not None:
            lat, lon, h = site
            print(vec("icrf_to_topo", enu(lat, lon) @ c2t))
            print(vec("site_icrf_m", c2t.T @ erfa.gd2gc(1, lon, lat, h)))
        print("end")
    for name, lat, lon, h in GEO:
        print("geo " + name)
        print("lat_lon_h %s %s %s" % (fmt(lat), fmt(lon), fmt(h)))
        print(vec("itrs_m", erfa.gd2gc(1, lon, lat, h)))
        print("end")


if __name__ == "__main__":
    main()
