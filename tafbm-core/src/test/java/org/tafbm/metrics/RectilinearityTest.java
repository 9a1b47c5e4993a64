package org.tafbm.metrics;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.tafbm.metrics.TestPolygons.wkt;

import org.junit.jupiter.api.Test;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.Polygon;
import org.locationtech.jts.geom.util.AffineTransformation;
import org.tafbm.metrics.TestPolygons.NlsPair;

class RectilinearityTest {

    @Test
    void rectanglesAndLShapesAnyOrientation() {
        Polygon l = wkt("POLYGON ((0 0, 3 0, 3 1, 1 1, 1 2.5, 0 2.5, 0 0))");
        assertThat(Rectilinearity.isRectilinear(l, 1, 0)).isTrue();
        assertThat(Rectilinearity.isRectilinear(TestPolygons.transform(l,
                AffineTransformation.rotationInstance(Math.toRadians(33))), 0.001, 0)).isTrue();
        assertThat(Rectilinearity.isRectilinear(TestPolygons.reversed(l), 1, 0)).isTrue();
    }

    @Test
    void collinearVerticesAreNoCorner() {
        assertThat(Rectilinearity.isRectilinear(wkt("POLYGON ((0 0, 1 0, 2 0, 2 1, 2 2, 0 2, 0 0))"), 1, 0)).isTrue();
        // a vertex bent by 0.5° still continues the wall at 1° tolerance, not at 0.1°
        double y = Math.tan(Math.toRadians(0.5));
        Polygon bent = wkt("POLYGON ((0 0, 1 " + y + ", 2 0, 2 2, 0 2, 0 0))");
        assertThat(Rectilinearity.isRectilinear(bent, 1, 0)).isTrue();
        assertThat(Rectilinearity.isRectilinear(bent, 0.1, 0)).isFalse();
    }

    @Test
    void shortSidesAreIgnored() {
        // a 2 cm chamfer at the corner (4, 0)
        Polygon chamfered = wkt("POLYGON ((0 0, 3.98 0, 4 0.02, 4 3, 0 3, 0 0))");
        assertThat(Rectilinearity.isRectilinear(chamfered, 1, 0.05)).isTrue();
        assertThat(Rectilinearity.isRectilinear(chamfered, 1, 0)).isFalse();
    }

    @Test
    void nonRightAnglesFail() {
        Polygon parallelogram = wkt("POLYGON ((0 0, 4 0, 4.5 3, 0.5 3, 0 0))"); // corners 80.5° and 99.5°
        assertThat(Rectilinearity.isRectilinear(parallelogram, 1, 0)).isFalse();
        assertThat(Rectilinearity.isRectilinear(parallelogram, 10, 0)).isTrue();
        assertThat(Rectilinearity.isRectilinear(wkt("POLYGON ((0 0, 4 0, 2 3, 0 0))"), 10, 0)).isFalse();
    }

    /**
     * Every vertex is within 1° of straight or of a right angle, but the bottom wall bends by 0.5° per vertex
     * (4.5° in all) and the top wall bends back: measured against each wall's first side this is not
     * rectilinear.
     */
    @Test
    void slowlyBendingWallsFail() {
        Coordinate[] c = new Coordinate[25];
        int k = 0;
        double x = 0;
        double y = 0;
        c[k++] = new Coordinate(x, y);
        for (int i = 0; i < 10; i++) { // bottom: directions 0°, 0.5°, … 4.5°
            double d = Math.toRadians(0.5 * i);
            x += Math.cos(d);
            y += Math.sin(d);
            c[k++] = new Coordinate(x, y);
        }
        double d = Math.toRadians(94.5); // right wall
        x += 5 * Math.cos(d);
        y += 5 * Math.sin(d);
        c[k++] = new Coordinate(x, y);
        // top: directions 184.5°, 184°, … 180°; length chosen so that the wall ends at x = 0
        double sumCos = 0;
        for (int i = 0; i < 10; i++) {
            sumCos += Math.cos(Math.toRadians(184.5 - 0.5 * i));
        }
        double len = -x / sumCos;
        for (int i = 0; i < 10; i++) {
            double di = Math.toRadians(184.5 - 0.5 * i);
            x += len * Math.cos(di);
            y += len * Math.sin(di);
            c[k++] = new Coordinate(i == 9 ? 0 : x, y);
        }
        c[k++] = new Coordinate(0, 0); // left wall straight down, closing
        Polygon p = TestPolygons.FACTORY.createPolygon(java.util.Arrays.copyOf(c, k));
        assertThat(p.isValid()).isTrue();
        assertThat(Rectilinearity.isRectilinear(p, 1, 0)).isFalse();
        assertThat(Rectilinearity.isRectilinear(p, 5, 0)).isTrue();
    }

    @Test
    void holesMustBeRectilinearToo() {
        Polygon ok = wkt("POLYGON ((0 0, 10 0, 10 10, 0 10, 0 0), (2 2, 2 4, 4 4, 4 2, 2 2))");
        Polygon bad = wkt("POLYGON ((0 0, 10 0, 10 10, 0 10, 0 0), (2 2, 2 4, 4 2, 2 2))");
        assertThat(Rectilinearity.isRectilinear(ok, 1, 0)).isTrue();
        assertThat(Rectilinearity.isRectilinear(bad, 1, 0)).isFalse();
    }

    @Test
    void emptyIsNotRectilinearAndArgumentsAreChecked() {
        assertThat(Rectilinearity.isRectilinear(wkt("POLYGON EMPTY"), 1, 0)).isFalse();
        assertThatThrownBy(() -> Rectilinearity.of(45, 0)).isInstanceOf(IllegalArgumentException.class)
                .hasMessageContaining("[0, 45)");
        assertThatThrownBy(() -> Rectilinearity.of(1, -1)).isInstanceOf(IllegalArgumentException.class)
                .hasMessageContaining(">= 0");
        assertThatThrownBy(() -> Rectilinearity.of(Double.NaN, 0)).isInstanceOf(IllegalArgumentException.class);
    }

    /** How rectilinear the real data is: printed, and at least some pairs qualify for rectilinear_kept. */
    @Test
    void nlsFootprints() {
        int a = 0;
        int b = 0;
        int both = 0;
        for (NlsPair p : TestPolygons.nlsPairs()) {
            boolean ra = Rectilinearity.isRectilinear(p.a(), 1, 0.05);
            boolean rb = Rectilinearity.isRectilinear(p.b(), 1, 0.05);
            a += ra ? 1 : 0;
            b += rb ? 1 : 0;
            both += ra && rb ? 1 : 0;
        }
        System.out.printf("NLS pairs rectilinear within 1° (sides < 5 cm ignored): %d detailed, %d generalized, "
                + "%d both, of %d%n", a, b, both, TestPolygons.nlsPairs().size());
        assertThat(both).isPositive();
    }
}
