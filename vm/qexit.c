/* qexit N: end the QEMU run with host exit status (N << 1) | 1 through the isa-debug-exit device
 * (-device isa-debug-exit,iobase=0xf4,iosize=0x04), so the guest's verdict is the VM's status. */
#include <stdlib.h>
#include <sys/io.h>

int main(int argc, char **argv)
{
    if (ioperm(0xf4, 4, 1))
        return 1;
    outl((unsigned)atoi(argc > 1 ? argv[1] : "0"), 0xf4);
    return 0;
}
