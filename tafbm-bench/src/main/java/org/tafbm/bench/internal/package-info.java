/** Benchmark data and report plumbing (not API): the tiled NLS pairs, synthetic footprints, a small JSON reader. */
package org.tafbm.bench.internal;
