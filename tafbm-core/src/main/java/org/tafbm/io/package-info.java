/** Reading the pairs table (id, wkt_detailed, wkt_generalized) that the CLI, the tests and the benchmarks share. */
package org.tafbm.io;
