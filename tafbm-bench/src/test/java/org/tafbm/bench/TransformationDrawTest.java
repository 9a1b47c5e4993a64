package org.tafbm.bench;

import static org.assertj.core.api.Assertions.assertThat;

import java.awt.geom.AffineTransform;
import java.awt.geom.Point2D;
import java.awt.image.BufferedImage;
import org.geotools.data.simple.SimpleFeatureCollection;
import org.geotools.data.simple.SimpleFeatureIterator;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.locationtech.jts.geom.Envelope;
import org.locationtech.jts.geom.Geometry;
import org.tafbm.bench.internal.MapCanvas;

/**
 * TransformationBenchmark's drawing pair draws what its javadoc says: every feature of the layer, the input's and
 * the process's output, inside the request image (none clipped), at both ends of the scale sweep. Times nothing.
 */
class TransformationDrawTest {
    private static final double EDGE = 1e-6;
    private static TransformationBenchmark.Layer layer;

    @BeforeAll
    static void setUp() {
        layer = new TransformationBenchmark.Layer();
        layer.setUp();
    }

    @Test
    void everyInputAndOutputFeatureIsDrawnInsideTheImageAtEveryScaleOfTheSweep() {
        assertThat(TransformationBenchmark.SCALES).hasSize(TransformationBenchmark.SWEEP_REQUESTS);
        for (String scale : TransformationBenchmark.SCALES) {
            SimpleFeatureCollection in = layer.layers[0];
            check(in, scale, "input");
            check(layer.morph(in, scale), scale, "tafbm:Morph output");
        }
    }

    /** The images at the ends of the sweep are the sizes the benchmark's javadoc states. */
    @Test
    void theImagesAtTheEndsOfTheSweepAreTheStatedSizes() {
        assertThat(layer.extent.getWidth()).isBetween(8832.5, 8833.5);
        assertThat(layer.extent.getHeight()).isBetween(2602.5, 2603.5);
        MapCanvas small = MapCanvas.open(layer.extent, Double.parseDouble(TransformationBenchmark.SCALES[0]));
        MapCanvas large = MapCanvas.open(layer.extent,
                Double.parseDouble(TransformationBenchmark.SCALES[TransformationBenchmark.SCALES.length - 1]));
        try {
            // g = 0.05 is 1:48,000, g = 0.95 1:12,000 (linear mapping from 1:10,000 to 1:50,000)
            assertThat(TransformationBenchmark.SCALES[0]).isEqualTo("48000.0");
            assertThat(large.image().getWidth()).isEqualTo(2631);
            assertThat(large.image().getHeight()).isEqualTo(777);
            assertThat(small.image().getWidth()).isEqualTo(660);
            assertThat(small.image().getHeight()).isEqualTo(196);
        } finally {
            small.dispose();
            large.dispose();
        }
    }

    /**
     * Each geometry's envelope is inside the image, and each paints a pixel when drawn on its own (on a canvas of
     * its envelope at the same scale: no neighbour's paint can stand in for it; thinned by 0.8 px, as drawn).
     */
    private static boolean paintsAlone(Geometry g, double scale) {
        MapCanvas own = MapCanvas.open(g.getEnvelopeInternal(), scale);
        try {
            own.draw(g);
        } finally {
            own.dispose();
        }
        BufferedImage img = own.image();
        for (int y = 0; y < img.getHeight(); y++) {
            for (int x = 0; x < img.getWidth(); x++) {
                if (img.getRGB(x, y) >>> 24 > 0) {
                    return true;
                }
            }
        }
        return false;
    }

    private static void check(SimpleFeatureCollection c, String scale, String what) {
        MapCanvas canvas = MapCanvas.open(layer.extent, Double.parseDouble(scale));
        AffineTransform t = canvas.toPixels();
        BufferedImage img = canvas.image();
        int features = 0;
        try (SimpleFeatureIterator it = c.features()) {
            while (it.hasNext()) {
                Geometry g = (Geometry) it.next().getDefaultGeometry();
                assertThat(g).as("%s at 1:%s: every feature has a geometry", what, scale).isNotNull();
                canvas.draw(g);
                features++;
                Envelope e = g.getEnvelopeInternal();
                Point2D lo = t.transform(new Point2D.Double(e.getMinX(), e.getMaxY()), null);
                Point2D hi = t.transform(new Point2D.Double(e.getMaxX(), e.getMinY()), null);
                // inside the 1 px margin the canvas promises (up to the transform's rounding: the extent's own
                // corners land on 1 px within 1e-9 px)
                assertThat(lo.getX()).as("%s at 1:%s, left edge", what, scale).isGreaterThanOrEqualTo(1 - EDGE);
                assertThat(lo.getY()).as("%s at 1:%s, top edge", what, scale).isGreaterThanOrEqualTo(1 - EDGE);
                assertThat(hi.getX()).as("%s at 1:%s, right edge", what, scale).isLessThanOrEqualTo(img.getWidth()
                        - 1 + EDGE);
                assertThat(hi.getY()).as("%s at 1:%s, bottom edge", what, scale)
                        .isLessThanOrEqualTo(img.getHeight() - 1 + EDGE);
                assertThat(paintsAlone(g, Double.parseDouble(scale)))
                        .as("%s at 1:%s: drawn on its own, %s paints a pixel", what, scale, g).isTrue();
            }
        } finally {
            canvas.dispose();
        }
        assertThat(features).isEqualTo(TransformationBenchmark.FEATURES);
        assertThat(canvas.shapes()).isEqualTo(features);
        assertThat(TransformationBenchmark.draw(c, layer.extent, scale)).isEqualTo(canvas.checksum());
    }
}
