package org.tafbm.bench.internal;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.data.Offset.offset;

import java.awt.geom.AffineTransform;
import java.awt.geom.NoninvertibleTransformException;
import java.awt.geom.Point2D;
import java.awt.image.BufferedImage;
import org.junit.jupiter.api.Test;
import org.locationtech.jts.algorithm.locate.IndexedPointInAreaLocator;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.Envelope;
import org.locationtech.jts.geom.Geometry;
import org.locationtech.jts.geom.Location;
import org.locationtech.jts.geom.Polygon;

/** The canvas draws a real footprint where it is, filled and outlined, and nothing elsewhere. */
class MapCanvasTest {
    private static final int OPAQUE_FILL = MapCanvas.FILL.getRGB();

    private static Polygon detailed(String id) {
        return NlsPairs.bundled().stream().filter(p -> p.id().equals(id)).findFirst().orElseThrow().detailed();
    }

    /**
     * Pair 416819348 (three courtyards) at 1:1000 (0.28 m pixels): every pixel whose centre is 2 px or more inside
     * the footprint is the opaque fill, every pixel 2 px or more outside it, courtyards included, is untouched
     * (transparent), and the outline is darker than the fill somewhere.
     */
    @Test
    void drawsTheFootprintFilledAndOutlinedAndNothingOutsideIt() throws NoninvertibleTransformException {
        Polygon footprint = detailed("416819348");
        Polygon before = (Polygon) footprint.copy();
        assertThat(footprint.getNumInteriorRing()).isEqualTo(3);
        double scale = 1000;
        double px = MapCanvas.pixelSize(scale);
        Envelope extent = new Envelope(footprint.getEnvelopeInternal());
        extent.expandBy(5.0);
        MapCanvas canvas = MapCanvas.open(extent, scale);
        canvas.draw(footprint);
        canvas.dispose();
        BufferedImage img = canvas.image();
        IndexedPointInAreaLocator deepInside = new IndexedPointInAreaLocator(footprint.buffer(-2 * px));
        IndexedPointInAreaLocator nearOrInside = new IndexedPointInAreaLocator(footprint.buffer(2 * px));
        IndexedPointInAreaLocator holes = new IndexedPointInAreaLocator(holes(footprint));
        AffineTransform toWorld = canvas.toPixels().createInverse();
        int inside = 0;
        int outside = 0;
        int inHoles = 0;
        int dark = 0;
        int partial = 0;
        for (int y = 0; y < img.getHeight(); y++) {
            for (int x = 0; x < img.getWidth(); x++) {
                Point2D w = toWorld.transform(new Point2D.Double(x + 0.5, y + 0.5), null);
                Coordinate c = new Coordinate(w.getX(), w.getY());
                int argb = img.getRGB(x, y);
                if (deepInside.locate(c) == Location.INTERIOR) {
                    assertThat(argb).as("pixel (%d, %d) deep inside", x, y).isEqualTo(OPAQUE_FILL);
                    inside++;
                } else if (nearOrInside.locate(c) == Location.EXTERIOR) {
                    assertThat(argb >>> 24).as("alpha of pixel (%d, %d) far outside", x, y).isZero();
                    outside++;
                    inHoles += holes.locate(c) == Location.INTERIOR ? 1 : 0;
                } else if (argb >>> 24 == 0xFF && (argb & 0xFF) < 0x55) {
                    dark++; // the black outline, at most antialiased with the grey fill
                } else if (argb >>> 24 > 0 && argb >>> 24 < 0xFF) {
                    partial++; // the outline's outer edge, antialiased against the transparent background
                }
            }
        }
        assertThat(inside).as("pixels deep inside").isGreaterThan(1000);
        assertThat(outside).as("pixels far outside").isGreaterThan(1000);
        assertThat(inHoles).as("pixels deep in the courtyards, left clear").isGreaterThan(100);
        assertThat(dark).as("outline pixels").isGreaterThan(100);
        assertThat(partial).as("antialiased pixels, partly covered").isGreaterThan(100);
        assertThat(canvas.shapes()).isEqualTo(1);
        assertThat(canvas.vertices()).isEqualTo(footprint.getNumPoints());
        assertThat(footprint.equalsExact(before)).as("the input is not touched").isTrue();
    }

    private static Geometry holes(Polygon p) {
        Polygon[] h = new Polygon[p.getNumInteriorRing()];
        for (int i = 0; i < h.length; i++) {
            h[i] = p.getFactory().createPolygon(p.getInteriorRingN(i));
        }
        return p.getFactory().createMultiPolygon(h);
    }

    /** The image covers the extent at 0.28 mm × the scale denominator per pixel, plus one pixel each side. */
    @Test
    void imageSizeIsTheExtentInStandardizedPixels() {
        Envelope extent = new Envelope(0, 1000, 0, 300);
        MapCanvas canvas = MapCanvas.open(extent, 10_000); // 2.8 m pixels
        // 1000 / 2.8 = 357.1 px, rounded up, and a pixel each side; 300 / 2.8 = 107.1
        assertThat(canvas.image().getWidth()).isEqualTo(360);
        assertThat(canvas.image().getHeight()).isEqualTo(110);
        Point2D corner = canvas.toPixels().transform(new Point2D.Double(0, 300), null);
        assertThat(corner.getX()).isEqualTo(1.0, offset(1e-9));
        assertThat(corner.getY()).isEqualTo(1.0, offset(1e-9));
        canvas.dispose();
    }

    @Test
    void nullAndEmptyGeometriesDrawNothing() {
        Polygon footprint = detailed("-2135753957");
        MapCanvas canvas = MapCanvas.open(footprint.getEnvelopeInternal(), 10_000);
        canvas.draw(null);
        canvas.draw(footprint.getFactory().createPolygon());
        canvas.dispose();
        assertThat(canvas.shapes()).isZero();
        BufferedImage img = canvas.image();
        for (int y = 0; y < img.getHeight(); y++) {
            for (int x = 0; x < img.getWidth(); x++) {
                assertThat(img.getRGB(x, y) >>> 24).isZero();
            }
        }
    }

    @Test
    void refusesBadRequests() {
        Envelope e = new Envelope(0, 100, 0, 100);
        assertThatThrownBy(() -> MapCanvas.open(null, 1000)).isInstanceOf(IllegalArgumentException.class);
        assertThatThrownBy(() -> MapCanvas.open(new Envelope(), 1000)).isInstanceOf(IllegalArgumentException.class);
        assertThatThrownBy(() -> MapCanvas.open(e, 0)).isInstanceOf(IllegalArgumentException.class);
        assertThatThrownBy(() -> MapCanvas.open(e, Double.NaN)).isInstanceOf(IllegalArgumentException.class);
        assertThatThrownBy(() -> MapCanvas.open(new Envelope(0, Double.NaN, 0, 10), 1000))
                .isInstanceOf(IllegalArgumentException.class).hasMessageContaining("finite");
        assertThatThrownBy(() -> MapCanvas.open(new Envelope(0, Double.POSITIVE_INFINITY, 0, 10), 1000))
                .isInstanceOf(IllegalArgumentException.class).hasMessageContaining("finite");
        // 10 km × 1.2 km at 1:1000 is 35,716 × 4,288 px, 153 Mpx: refused (no side alone is too long), not an
        // OutOfMemoryError
        assertThatThrownBy(() -> MapCanvas.open(new Envelope(0, 10_000, 0, 1_200), 1000))
                .isInstanceOf(IllegalArgumentException.class).hasMessageContaining("exceeds");
    }
}
