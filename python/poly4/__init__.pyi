# Type stubs for poly4 (the signatures mirror cv2 4.x; see help(poly4.solvePnP)).
from typing import Any, List, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

MatLike = Union[npt.NDArray[np.floating], Sequence[Sequence[float]]]

__version__: str

SOLVEPNP_POLY4: int
SOLVEPNP_GAO_TANG: int
SOLVEPNP_P3P_E3Q3: int
REFINE_LOSS_TRIVIAL: int
REFINE_LOSS_HUBER: int
REFINE_LOSS_CAUCHY: int
TAG_DETECTOR_APRILTAG: int
TAG_DETECTOR_ARUCO: int
P4P_BATCH_AUTO: int
P4P_BATCH_SCALAR: int
P4P_BATCH_SIMD128: int
P4P_BATCH_AVX2: int
P4P_BATCH_AVX512: int
P4P_BATCH_AVX512_256: int

def solvePnP(objectPoints: MatLike, imagePoints: MatLike, cameraMatrix: MatLike, distCoeffs: Optional[MatLike],
             rvec: Optional[np.ndarray] = ..., tvec: Optional[np.ndarray] = ..., useExtrinsicGuess: bool = ...,
             flags: int = ...) -> Tuple[bool, Optional[np.ndarray], Optional[np.ndarray]]: ...
def solvePnPGeneric(objectPoints: MatLike, imagePoints: MatLike, cameraMatrix: MatLike, distCoeffs: Optional[MatLike],
                    rvecs: Optional[Sequence[np.ndarray]] = ..., tvecs: Optional[Sequence[np.ndarray]] = ...,
                    useExtrinsicGuess: bool = ..., flags: int = ..., rvec: Optional[np.ndarray] = ...,
                    tvec: Optional[np.ndarray] = ..., reprojectionError: Optional[np.ndarray] = ...
                    ) -> Tuple[int, Tuple[np.ndarray, ...], Tuple[np.ndarray, ...], np.ndarray]: ...
class RansacParams:
    threshold: float
    confidence: float
    maxIterations: int
    randomSeed: int
    seedsPerFamily: int
    seedRejection: float
    unitingTolerance: float
    localOptimization: bool
    useExtrinsicGuess: bool
    finalLoss: int
    finalLossScale: float
    solver: int
    def __init__(self, *, threshold: float = ..., confidence: float = ..., maxIterations: int = ...,
                 randomSeed: int = ..., seedsPerFamily: int = ..., seedRejection: float = ...,
                 unitingTolerance: float = ..., localOptimization: bool = ..., useExtrinsicGuess: bool = ...,
                 finalLoss: int = ..., finalLossScale: float = ..., solver: int = ...) -> None: ...
    def __repr__(self) -> str: ...

class RansacStats:
    iterations: int
    seedsDrawn: int
    seedsRejected: int
    seedsUnited: int
    poses: int
    posesScored: int
    inliers: int

def solvePnPRansac(objectPoints: MatLike, imagePoints: MatLike, cameraMatrix: MatLike, distCoeffs: Optional[MatLike],
                   rvec: Optional[np.ndarray] = ..., tvec: Optional[np.ndarray] = ..., useExtrinsicGuess: bool = ...,
                   iterationsCount: int = ..., reprojectionError: float = ..., confidence: float = ...,
                   inliers: Optional[np.ndarray] = ..., flags: int = ..., params: Any = ...
                   ) -> Tuple[bool, np.ndarray, np.ndarray, Optional[np.ndarray]]: ...
def solvePnPRansacStats(objectPoints: MatLike, imagePoints: MatLike, cameraMatrix: MatLike,
                        distCoeffs: Optional[MatLike], params: Optional[RansacParams] = ...
                        ) -> Tuple[bool, np.ndarray, np.ndarray, Optional[np.ndarray], RansacStats]: ...
def solvePnPRefineCeres(objectPoints: MatLike, imagePoints: MatLike, cameraMatrix: MatLike,
                        distCoeffs: Optional[MatLike], rvec: np.ndarray, tvec: np.ndarray,
                        criteria: Tuple[int, int, float] = ..., loss: int = ..., lossScale: float = ...
                        ) -> Tuple[np.ndarray, np.ndarray]: ...
def refineSquareTagPose(image: MatLike, tagSize: float, borderCells: int, cameraMatrix: MatLike,
                        distCoeffs: Optional[MatLike], rvec: MatLike, tvec: MatLike
                        ) -> Tuple[bool, np.ndarray, np.ndarray]: ...
class SquareTagPose:
    rvec: np.ndarray
    tvec: np.ndarray
    rms: float
    refinedOnBorder: bool
    picked: int
    solutionRvecs: List[np.ndarray]
    solutionTvecs: List[np.ndarray]
    solutionErrors: List[float]

def estimateSquareTagPose(corners: MatLike, tagSize: float, cameraMatrix: MatLike, distCoeffs: Optional[MatLike],
                          image: Optional[MatLike] = ..., detector: int = ..., family: str = ...,
                          previousRvec: Optional[MatLike] = ...) -> Tuple[bool, SquareTagPose]: ...
def estimateTagPose(corners: MatLike, tagSize: float, cameraMatrix: MatLike, distCoeffs: Optional[MatLike],
                    image: Optional[MatLike] = ..., detector: str = ..., family: str = ..., previous: Any = ...
                    ) -> Tuple[bool, Optional[np.ndarray], Optional[np.ndarray], Optional[float],
                               List[Tuple[np.ndarray, np.ndarray, float]]]: ...
def solveP4PBatch(objectQuads: MatLike, rayQuads: MatLike, solutionsPerTuple: int = ..., polishIterations: int = ...,
                  minCosine: float = ...) -> Tuple[int, np.ndarray, np.ndarray, np.ndarray]: ...
def p4pBatchPoses(objectQuads: MatLike, cameraPoints: MatLike) -> Tuple[int, np.ndarray, np.ndarray]: ...
def setP4PBatchPath(path: int) -> None: ...
def getP4PBatchPath(batchSize: int = ...) -> int: ...
def getRequestedP4PBatchPath() -> int: ...
def isP4PBatchPathSupported(path: int) -> bool: ...
def p4pBatchPathName(path: int) -> str: ...
def solveP3P(objectPoints: MatLike, imagePoints: MatLike, cameraMatrix: MatLike, distCoeffs: Optional[MatLike],
             flags: int, rvecs: Optional[Sequence[MatLike]] = ...,
             tvecs: Optional[Sequence[MatLike]] = ...) -> Tuple[int, Sequence[np.ndarray], Sequence[np.ndarray]]: ...
def solve3Q3(coefficients: MatLike) -> np.ndarray: ...
def e3q3Case(coefficients: MatLike) -> int: ...
def solve3Q3Batch(coefficients: MatLike) -> Tuple[int, np.ndarray, np.ndarray]: ...
def solveP3PBatch(objectTriples: MatLike, rayTriples: MatLike) -> Tuple[int, np.ndarray, np.ndarray]: ...
def patch_cv2() -> None: ...
def unpatch_cv2() -> None: ...
