package org.tafbm.cli.render;

/** The scale label text the pictures use, for the commands' own messages. */
public final class DemoPageLabels {
    private DemoPageLabels() {
    }

    /** {@code 1:10,000}. */
    public static String scale(double denominator) {
        return MapView.Labels.scale(denominator);
    }
}
