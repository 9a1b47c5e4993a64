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
import org.locationtech.jts.geom.Point;
import org.tafbm.bench.internal.MapCanvas;

/**
 * TransformationBenchmark's drawing pair draws what its javadoc says: every feature of the layer, the input's and
 * the process's output, inside the request image (none clipped), at both ends of the scale sweep. Times nothing.
 */
class TransformationDrawTest {
    private static TransformationBenchmark.Layer layer;

    @BeforeAll
    static void setUp() {
        layer = new TransformationBenchmark.Layer();
        layer.setUp();
    }

    @Test
    void everyInputAndOutputFeatureIsDrawnInsideTheImageAtBothEndsOfTheSweep() {
        String[] ends = {TransformationBenchmark.SCALES[0],
            TransformationBenchmark.SCALES[TransformationBenchmark.SCALES.length - 1]};
        for (String scale : ends) {
            SimpleFeatureCollection in = layer.layers[0];
            check(in, scale, "input");
            check(layer.morph(in, scale), scale, "tafbm:Morph output");
        }
    }

    /** Each geometry's envelope is inside the image; the pixel at its interior point has been painted. */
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
                assertThat(lo.getX()).as("%s at 1:%s, left edge", what, scale).isGreaterThanOrEqualTo(0.5);
                assertThat(lo.getY()).as("%s at 1:%s, top edge", what, scale).isGreaterThanOrEqualTo(0.5);
                assertThat(hi.getX()).as("%s at 1:%s, right edge", what, scale).isLessThanOrEqualTo(img.getWidth()
                        - 0.5);
                assertThat(hi.getY()).as("%s at 1:%s, bottom edge", what, scale)
                        .isLessThanOrEqualTo(img.getHeight() - 0.5);
                Point inner = g.getInteriorPoint();
                Point2D p = t.transform(new Point2D.Double(inner.getX(), inner.getY()), null);
                assertThat(img.getRGB((int) p.getX(), (int) p.getY()) >>> 24)
                        .as("%s at 1:%s: alpha at the interior point of %s", what, scale, g).isPositive();
            }
        }
        canvas.dispose();
        assertThat(features).isEqualTo(TransformationBenchmark.FEATURES);
        assertThat(canvas.shapes()).isEqualTo(features);
        assertThat(TransformationBenchmark.draw(c, layer.extent, scale)).isEqualTo(canvas.checksum());
    }
}
