/**
 * Pairing the features of a detailed layer with those of a generalized layer (by a shared attribute or by
 * largest overlap). Geographic data is morphed in tafbm-core's {@link org.tafbm.frame.LocalFrame}. Part of the
 * application, not an API: no stability promise.
 */
package org.tafbm.cli.match;
