/**
 * Pictures of a morph: a PNG strip of scales (like Figure 9 of Li, Li &amp; Xie 2017), an animated GIF of a zoom
 * and the self-contained HTML page of {@code tafbm demo}. Java2D, headless. Part of the application, not an
 * API: no stability promise.
 */
package org.tafbm.cli.render;
