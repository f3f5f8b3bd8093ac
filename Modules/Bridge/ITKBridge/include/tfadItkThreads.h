#ifndef tfadItkThreads_h
#define tfadItkThreads_h

namespace tfad
{
/** \brief Sets the threads of the whole toolkit: ITK's global default and TFAD's shared pool.
 *
 * Both start from ITK_GLOBAL_DEFAULT_NUMBER_OF_THREADS (else the hardware's threads); this
 * keeps them equal when an application chooses (the command line's `--threads`). Returns
 * the count in force. Not from inside a parallel loop.
 */
unsigned SetNumberOfThreads(unsigned count);

} // namespace tfad

#endif
