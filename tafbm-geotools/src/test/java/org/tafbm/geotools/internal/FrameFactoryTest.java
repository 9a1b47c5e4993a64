package org.tafbm.geotools.internal;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import net.sf.geographiclib.Geodesic;
import net.sf.geographiclib.GeodesicData;
import org.geotools.referencing.CRS;
import org.junit.jupiter.api.Test;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.Envelope;
import org.locationtech.jts.geom.Geometry;
import org.locationtech.jts.geom.GeometryFactory;
import org.locationtech.jts.geom.Polygon;
import org.locationtech.jts.io.WKTReader;
import org.tafbm.frame.LocalFrame;

/**
 * The local metric frame read from a CRS: axis order, units and ellipsoid here, the math of tafbm-core's
 * {@link LocalFrame}, all checked against GeographicLib's geodesics on WGS84 (an independent implementation).
 */
class FrameFactoryTest {
    private static final GeometryFactory GF = new GeometryFactory();

    @Test
    void projectedAndUnknownCrsUseTheIdentity() throws Exception {
        assertThat(FrameFactory.forCrs(CRS.decode("EPSG:3067")).isGeographic()).isFalse();
        assertThat(FrameFactory.forCrs(null).isGeographic()).isFalse();
        Geometry g = new WKTReader().read("POLYGON ((0 0, 10 0, 10 10, 0 0))");
        FrameFactory.Frame f = FrameFactory.projected().around(g.getEnvelopeInternal());
        assertThat(f.project(g)).isSameAs(g);
        assertThat(f.unproject(g)).isSameAs(g);
    }

    @Test
    void roundTripIsExactAndInputIsNotChanged() throws Exception {
        FrameFactory frames = FrameFactory.forCrs(CRS.decode("EPSG:4326", true));
        Geometry g = new WKTReader().read(
                "POLYGON ((24.9381 60.1699, 24.9386 60.1699, 24.9386 60.1702, 24.9381 60.1702, 24.9381 60.1699))");
        String before = g.toText();
        FrameFactory.Frame f = frames.around(g.getEnvelopeInternal());
        Geometry local = f.project(g);
        assertThat(g.toText()).isEqualTo(before);
        assertThat(local.getEnvelopeInternal().getWidth()).isBetween(27.0, 29.0); // 0.0005° of longitude at 60° N
        assertThat(f.unproject(local).equalsExact(g, 1e-12)).isTrue();
    }

    /** A 40 m square laid out in the local frame is a 40 m square on the WGS84 ellipsoid, corners at 90°. */
    @Test
    void squaresInTheFrameAreSquaresOnTheEllipsoid() throws Exception {
        FrameFactory frames = FrameFactory.forCrs(CRS.decode("EPSG:4326", true));
        for (double lat : new double[] {0.0, 45.0, 60.17, 70.0}) {
            Envelope around = new Envelope(24.93, 24.94, lat - 0.0002, lat + 0.0002);
            FrameFactory.Frame f = frames.around(around);
            // turned by 30° so that both axes are exercised
            double c = Math.cos(Math.toRadians(30)) * 40;
            double s = Math.sin(Math.toRadians(30)) * 40;
            Coordinate[] sq = {new Coordinate(-20, -20), new Coordinate(-20 + c, -20 + s),
                new Coordinate(-20 + c - s, -20 + s + c), new Coordinate(-20 - s, -20 + c), new Coordinate(-20, -20)};
            Polygon geo = (Polygon) f.unproject(GF.createPolygon(sq));
            Coordinate[] p = geo.getExteriorRing().getCoordinates();
            for (int i = 0; i < 4; i++) {
                GeodesicData side = Geodesic.WGS84.Inverse(p[i].y, p[i].x, p[i + 1].y, p[i + 1].x);
                assertThat(side.s12).as("side %d at %s°", i, lat).isCloseTo(40.0, org.assertj.core.data.Offset.offset(0.005));
                GeodesicData next = Geodesic.WGS84.Inverse(p[i + 1].y, p[i + 1].x, p[(i + 2) % 4].y, p[(i + 2) % 4].x);
                double turn = Math.abs(((next.azi1 - side.azi2) % 360 + 540) % 360 - 180);
                assertThat(turn).as("corner %d at %s°", i + 1, lat)
                        .isCloseTo(90.0, org.assertj.core.data.Offset.offset(0.01));
            }
        }
    }

    @Test
    void latitudeFirstAxesAreReadFromTheCrs() throws Exception {
        FrameFactory lonFirst = FrameFactory.forCrs(CRS.decode("EPSG:4326", true));
        FrameFactory latFirst = FrameFactory.forCrs(CRS.decode("EPSG:4326"));
        Geometry lonLat = new WKTReader().read("POLYGON ((24.93 60.17, 24.931 60.17, 24.931 60.1705, 24.93 60.17))");
        Geometry latLon = new WKTReader().read("POLYGON ((60.17 24.93, 60.17 24.931, 60.1705 24.931, 60.17 24.93))");
        Geometry x = lonFirst.around(lonLat.getEnvelopeInternal()).project(lonLat);
        Geometry y = latFirst.around(latLon.getEnvelopeInternal()).project(latLon);
        assertThat(x.equalsExact(y, 1e-9)).isTrue();
    }

    @Test
    void aFootprintAcrossTheAntimeridianStaysWhole() throws Exception {
        FrameFactory frames = FrameFactory.forCrs(CRS.decode("EPSG:4326", true));
        Geometry g = new WKTReader().read(
                "POLYGON ((179.9999 -16.5, -179.9999 -16.5, -179.9999 -16.4999, 179.9999 -16.4999, 179.9999 -16.5))");
        // centre the frame on the footprint's side of the antimeridian
        FrameFactory.Frame f = frames.around(new Envelope(179.9999, 179.9999, -16.5, -16.4999));
        Envelope local = f.project(g).getEnvelopeInternal();
        assertThat(local.getWidth()).isLessThan(30); // 0.0002° ≈ 21 m, not 360°
    }

    /** The frame of a WGS84 layer is the core's frame on the WGS84 ellipsoid, whatever the axis order. */
    @Test
    void theMathIsTheCoresOnTheCrsEllipsoid() throws Exception {
        FrameFactory lonFirst = FrameFactory.forCrs(CRS.decode("EPSG:4326", true));
        FrameFactory latFirst = FrameFactory.forCrs(CRS.decode("EPSG:4326"));
        Geometry lonLat = new WKTReader().read("POLYGON ((24.93 60.17, 24.931 60.17, 24.931 60.1705, 24.93 60.17))");
        Geometry latLon = new WKTReader().read("POLYGON ((60.17 24.93, 60.17 24.931, 60.1705 24.931, 60.17 24.93))");
        LocalFrame core = LocalFrame.about(24.9305, 60.17025, 6_378_137.0, 6_356_752.314245179);
        Geometry expected = core.toLocal(lonLat);
        FrameFactory.Frame f = lonFirst.around(lonLat.getEnvelopeInternal());
        assertThat(f.project(lonLat).equalsExact(expected, 1e-9)).isTrue();
        assertThat(latFirst.around(latLon.getEnvelopeInternal()).project(latLon).equalsExact(expected, 1e-9)).isTrue();
        assertThat(f.metresPerMapUnit()).isCloseTo(core.metresPerDegreeLatitude(), org.assertj.core.data.Offset.offset(1e-6));
        assertThat(FrameFactory.projected().around(lonLat.getEnvelopeInternal()).metresPerMapUnit()).isEqualTo(1.0);
    }

    @Test
    void aResultAcrossTheAntimeridianIsNotWrappedBack() throws Exception {
        FrameFactory frames = FrameFactory.forCrs(CRS.decode("EPSG:4326", true));
        Geometry g = new WKTReader().read(
                "POLYGON ((179.9999 -16.5, -179.9999 -16.5, -179.9999 -16.4999, 179.9999 -16.4999, 179.9999 -16.5))");
        FrameFactory.Frame f = frames.around(new Envelope(179.9999, 179.9999, -16.5, -16.4999));
        Geometry back = f.unproject(f.project(g));
        assertThat(back.getEnvelopeInternal().getMaxX()).isCloseTo(180.0001, org.assertj.core.data.Offset.offset(1e-9));
        assertThat(back.getEnvelopeInternal().getWidth()).isCloseTo(0.0002, org.assertj.core.data.Offset.offset(1e-9));
        assertThat(back.isValid()).isTrue();
    }

    @Test
    void aFrameAtAPoleIsRefused() throws Exception {
        FrameFactory frames = FrameFactory.forCrs(CRS.decode("EPSG:4326", true));
        assertThatThrownBy(() -> frames.around(new Envelope(10, 10.001, 89.9, 89.901)))
                .isInstanceOf(IllegalArgumentException.class).hasMessageContaining("away from the poles");
        FrameFactory latFirst = FrameFactory.forCrs(CRS.decode("EPSG:4326"));
        assertThatThrownBy(() -> latFirst.around(new Envelope(-89.9, -89.901, 10, 10.001)))
                .isInstanceOf(IllegalArgumentException.class).hasMessageContaining("away from the poles");
        // a longitude of 89.9 is not a latitude
        assertThat(frames.around(new Envelope(89.9, 89.901, 10, 10.001)).isIdentity()).isFalse();
    }
}
