/** Side matching between a detailed and a generalized ring (section 3.3 of Li, Li &amp; Xie 2017; eq. 5-8). */
package org.tafbm.matching;
